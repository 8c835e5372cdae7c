# corpus task 155-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['acceleration', 'velocity', 'position'], 0 obstacles, far (passive excursion 1.214)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.48
start:
  shoulder_pan_joint: [0.2257, 0.0]
  shoulder_lift_joint: [-1.3761, 0.0]
  elbow_joint: [1.4805, 0.0]
  wrist_1_joint: [-1.43, 0.0]
  wrist_2_joint: [-1.5695, 0.0]
  wrist_3_joint: [-0.195, 0.0]
goal:
  shoulder_pan_joint: [0.316270388661778, 0.4092749587127725]
  shoulder_lift_joint: [-1.4544353697064736, -0.08533990616905962]
  elbow_joint: [2.124501084368542, 0.7184752366096]
  wrist_1_joint: [-0.21608356385108995, 0.33429083856997865]
  wrist_2_joint: [-3.5634044080511997, -1.5444331948536572]
  wrist_3_joint: [0.9688900499020503, 0.5934921507635829]
control: {basis: bspline, knots: 5}
bounds:
- {joint: elbow_joint, quantity: acceleration, lower: -1.1234076818680756, upper: 0.49061779572760517}
- {joint: all, quantity: velocity, lower: -1.6448162369136052, upper: 1.6448162369136052}
- {joint: shoulder_pan_joint, quantity: position, lower: -0.07650234315645107, upper: 0.3283607689537152}
solver: {tolerance: 1.0e-06}
