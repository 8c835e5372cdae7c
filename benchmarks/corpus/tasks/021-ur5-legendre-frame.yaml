# corpus task 021-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, swing-up (passive excursion 8.156)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.212, wrist_3_joint: 0.255}
horizon: 2.95
start:
  shoulder_pan_joint: [0.1063, 0.0]
  shoulder_lift_joint: [-1.6982, 0.0]
  elbow_joint: [1.7554, 0.0]
  wrist_1_joint: [-1.3226, 0.0]
  wrist_2_joint: [-1.2141, 0.0]
  wrist_3_joint: [-0.9576, 0.0]
goal:
  frame: tool0
  position: [-0.17784177911474908, 0.010571618781490065, -0.0746621886108294]
  axes: [x, y]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-06}
