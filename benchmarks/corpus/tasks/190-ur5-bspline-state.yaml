# corpus task 190-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['position', 'acceleration', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 2.662)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.64
start:
  shoulder_pan_joint: [-0.7689, 0.0]
  shoulder_lift_joint: [-1.3852, 0.0]
  elbow_joint: [1.5873, 0.0]
  wrist_1_joint: [-1.3791, 0.0]
  wrist_2_joint: [-1.6578, 0.0]
  wrist_3_joint: [0.506, 0.0]
goal:
  shoulder_pan_joint: [-0.7407691882667831, -0.11704029596514094]
  shoulder_lift_joint: [-0.22137050877869466, 0.5812752875809263]
  elbow_joint: [2.9666854908099567, -3.094433455692534]
  wrist_1_joint: [-2.3636748870210678, -0.6585375774426663]
  wrist_2_joint: [-1.800497423406072, 0.020549646241029278]
  wrist_3_joint: [0.5566847347230232, -0.08349046922928102]
control: {basis: bspline, knots: 4}
bounds:
- {joint: wrist_1_joint, quantity: position, lower: -2.4269834957774417, upper: -1.315791391243626}
- {joint: shoulder_pan_joint, quantity: acceleration, lower: -0.21642402544142872, upper: 0.7139428872928625}
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
