# corpus task 251-panda-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds none, 0 obstacles, swing-up (passive excursion 2.525)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.007}
horizon: 2.5
start:
  panda_joint1: [-0.4831, 0.0]
  panda_joint2: [0.6774, 0.0]
  panda_joint3: [1.6533, 0.0]
  panda_joint4: [-1.3742, 0.0]
  panda_joint5: [-0.16, 0.0]
  panda_joint6: [2.3124, 0.0]
  panda_joint7: [-0.6208, 0.0]
  panda_finger_joint1: [0.017, 0.0]
  panda_finger_joint2: [0.03, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.5422175582855534, 0.445564718397416, 0.11788768979644032]
  axes: [x, y, z]
control: {basis: legendre, degree: 6}
solver: {tolerance: 0.0001}
