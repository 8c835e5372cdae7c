# corpus task 285-ur5-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, far (passive excursion 0.688)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.23
start:
  shoulder_pan_joint: [0.4602, 0.0]
  shoulder_lift_joint: [-1.7169, 0.0]
  elbow_joint: [1.5357, 0.0]
  wrist_1_joint: [-1.5739, 0.0]
  wrist_2_joint: [-1.8728, 0.0]
  wrist_3_joint: [0.9959, 0.0]
goal:
  frame: tool0
  position: [-0.2177990048334773, 0.19396620979229082, -0.22957882316422057]
  axes: [x, y]
control: {basis: fourier, harmonics: 5}
solver: {tolerance: 1.0e-06}
