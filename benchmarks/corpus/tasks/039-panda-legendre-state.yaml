# corpus task 039-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 9.087)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
horizon: 1.98
start:
  panda_joint1: [0.4145, 0.0]
  panda_joint2: [-0.8511, 0.0]
  panda_joint3: [0.2131, 0.0]
  panda_joint4: [-0.6733, 0.0]
  panda_joint5: [1.4926, 0.0]
  panda_joint6: [1.4355, 0.0]
  panda_joint7: [-0.8718, 0.0]
  panda_finger_joint1: [0.0154, 0.0]
  panda_finger_joint2: [0.0144, 0.0]
goal:
  panda_joint1: [1.0111953924438064, 0.5135214428454585]
  panda_joint2: [-2.298146286711552, -1.5745123118448217]
  panda_joint3: [1.3636333785375157, 1.1080336837810043]
  panda_joint4: [8.414166029023507, 4.6677155205712975]
  panda_joint5: [0.399400325289925, -1.3541882858675267]
  panda_joint6: [0.435035953484028, -1.1921923088631166]
  panda_joint7: [0.13276622476366592, 0.5453528435915469]
  panda_finger_joint1: [-0.0005600502553411695, -0.015755005488645092]
  panda_finger_joint2: [0.010427633789432593, -0.002565374891668285]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: velocity, lower: -9.609490028037575, upper: 9.609490028037575}
solver: {tolerance: 0.0001}
