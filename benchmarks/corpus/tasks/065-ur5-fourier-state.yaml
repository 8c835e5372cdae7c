# corpus task 065-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, far (passive excursion 1.816)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.97
start:
  shoulder_pan_joint: [-0.4841, 0.0]
  shoulder_lift_joint: [-1.8591, 0.0]
  elbow_joint: [1.7533, 0.0]
  wrist_1_joint: [-1.2364, 0.0]
  wrist_2_joint: [-1.676, 0.0]
  wrist_3_joint: [0.2775, 0.0]
goal:
  shoulder_pan_joint: [-0.35038441690409616, 0.24714923724156962]
  shoulder_lift_joint: [-0.29933857631168964, 0.6049943868326075]
  elbow_joint: [1.5377330009405286, -0.006235656303810493]
  wrist_1_joint: [-0.31548421007586014, 0.2524471899819881]
  wrist_2_joint: [0.38273323680257054, 1.71846277061653]
  wrist_3_joint: [-1.53802143985418, -1.0353493152709417]
control: {basis: fourier, harmonics: 5}
solver: {tolerance: 1.0e-06}
