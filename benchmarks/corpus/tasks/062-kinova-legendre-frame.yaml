# corpus task 062-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 3.802)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.265}
horizon: 2.37
start:
  j2s6s200_joint_1: [0.7445, 0.0]
  j2s6s200_joint_2: [2.9368, 0.0]
  j2s6s200_joint_3: [3.3246, 0.0]
  j2s6s200_joint_4: [-0.1999, 0.0]
  j2s6s200_joint_5: [2.2377, 0.0]
  j2s6s200_joint_6: [0.4292, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.06988391307163674, -0.4970286997117018, -0.24273827445632973]
  axes: [x, y, z]
control: {basis: legendre, degree: 7}
solver: {tolerance: 1.0e-06}
