# corpus task 144-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['torque', 'position', 'acceleration'], 0 obstacles, far (passive excursion 1.547)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 1.78
start:
  shoulder_pan_joint: [0.2061, 0.0]
  shoulder_lift_joint: [-1.231, 0.0]
  elbow_joint: [1.2525, 0.0]
  wrist_1_joint: [-1.3103, 0.0]
  wrist_2_joint: [-1.7311, 0.0]
  wrist_3_joint: [-0.6743, 0.0]
goal:
  shoulder_pan_joint: [0.5610771228100422, 0.25511786128117536]
  shoulder_lift_joint: [-1.5649809082794741, -0.29198509490246305]
  elbow_joint: [1.020015802549348, -0.14170428077290798]
  wrist_1_joint: [0.23664107674534451, 1.3802624710273863]
  wrist_2_joint: [-1.2813350308835287, 0.46694265391965367]
  wrist_3_joint: [-0.6064206990496668, -0.5395138481541257]
control: {basis: bspline, knots: 7}
bounds:
- {joint: wrist_2_joint, quantity: torque, lower: -0.3668200646942295, upper: 0.5936651956030596}
- {joint: wrist_1_joint, quantity: position, lower: -1.3751464342789603, upper: 0.3014875110243047}
- {joint: wrist_2_joint, quantity: acceleration, lower: -1.0391760576907143, upper: 2.110563138301169}
solver: {tolerance: 1.0e-06}
