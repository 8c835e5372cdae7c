# corpus task 306-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 6.95)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.279}
horizon: 2.41
start:
  j2s6s200_joint_1: [0.8428, 0.0]
  j2s6s200_joint_2: [3.3235, 0.0]
  j2s6s200_joint_3: [2.5031, 0.0]
  j2s6s200_joint_4: [0.3969, 0.0]
  j2s6s200_joint_5: [4.0619, 0.0]
  j2s6s200_joint_6: [-0.0673, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [0.5192564482492414, 0.1650943874017763, -0.17343658267559817]
  axes: [x, y, z]
control: {basis: legendre, degree: 6}
bounds:
- {joint: j2s6s200_joint_5, quantity: torque, lower: -2.9367973518911104, upper: 5.021858070695232}
solver: {tolerance: 1.0e-06}
