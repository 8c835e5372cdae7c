# corpus task 020-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['acceleration', 'position', 'urdf_limit'], 0 obstacles, far (passive excursion 1.705)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
horizon: 2.63
start:
  shoulder_pan_joint: [0.9221, 0.0]
  shoulder_lift_joint: [-1.3965, 0.0]
  elbow_joint: [1.6282, 0.0]
  wrist_1_joint: [-1.5311, 0.0]
  wrist_2_joint: [-1.534, 0.0]
  wrist_3_joint: [0.2799, 0.0]
goal:
  shoulder_pan_joint: [0.5215247712948105, -0.13561095263440848]
  shoulder_lift_joint: [1.894892597308185, 1.7472320197335975]
  elbow_joint: [1.846949756200743, -0.018690999243982764]
  wrist_1_joint: [-3.2364237771944544, -0.7701882693087266]
  wrist_2_joint: [-1.0532880763263943, 0.41885181136778127]
  wrist_3_joint: [0.39665186452295015, -0.11375410585881683]
control: {basis: bspline, knots: 5}
bounds:
- {joint: wrist_2_joint, quantity: acceleration, lower: -0.5425739398553951, upper: 1.2361683229052673}
- {joint: wrist_1_joint, quantity: position, lower: -3.307913873144852, upper: -1.4563036169176122}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
