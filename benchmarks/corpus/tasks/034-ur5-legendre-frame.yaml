# corpus task 034-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, far (passive excursion 1.226)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.243, wrist_3_joint: 0.202}
horizon: 2.54
start:
  shoulder_pan_joint: [0.651, 0.0]
  shoulder_lift_joint: [-1.3893, 0.0]
  elbow_joint: [1.2579, 0.0]
  wrist_1_joint: [-1.5683, 0.0]
  wrist_2_joint: [-1.8572, 0.0]
  wrist_3_joint: [-0.4284, 0.0]
goal:
  frame: tool0
  position: [0.0588084085520118, 0.013605336096003152, 0.2912336112853994]
  axes: [x, y, z]
control: {basis: legendre, degree: 4}
solver: {tolerance: 1.0e-06}
