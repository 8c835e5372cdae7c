# corpus task 191-ur5-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['acceleration', 'urdf_limit'], 0 obstacles, far (passive excursion 1.881)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 1.91
start:
  shoulder_pan_joint: [0.7601, 0.0]
  shoulder_lift_joint: [-1.5221, 0.0]
  elbow_joint: [1.2103, 0.0]
  wrist_1_joint: [-1.371, 0.0]
  wrist_2_joint: [-1.8771, 0.0]
  wrist_3_joint: [-0.8562, 0.0]
goal:
  frame: tool0
  position: [0.16203854262350148, -0.12889704912214817, -0.22266769667227287]
  axes: [x, y]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder_lift_joint, quantity: acceleration, lower: -3.5708601366317247, upper: 1.4193150484804762}
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
