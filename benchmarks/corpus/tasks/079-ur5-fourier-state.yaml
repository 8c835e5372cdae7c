# corpus task 079-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 6.767)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.239, wrist_3_joint: 0.086}
horizon: 2.14
start:
  shoulder_pan_joint: [-0.9376, 0.0]
  shoulder_lift_joint: [-1.4632, 0.0]
  elbow_joint: [1.8944, 0.0]
  wrist_1_joint: [-1.392, 0.0]
  wrist_2_joint: [-1.5852, 0.0]
  wrist_3_joint: [0.7205, 0.0]
goal:
  shoulder_pan_joint: [-4.837674523938929, -0.5526032521036922]
  shoulder_lift_joint: [11.985668747790285, 12.294773144336558]
  elbow_joint: [0.5281261779359959, -0.25866324791705747]
  wrist_1_joint: [-8.159418397603531, -5.678638048361467]
  wrist_2_joint: [-10.426892600440869, -7.073948514908838]
  wrist_3_joint: [1.506812700448568, 0.008699838776508075]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: elbow_joint, quantity: torque, lower: -29.042272261831492, upper: 83.89034756927443}
- {joint: shoulder_pan_joint, quantity: acceleration, lower: -8.006029031539066, upper: 6.815447264319198}
solver: {tolerance: 1.0e-05}
