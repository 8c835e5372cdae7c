# corpus task 357-ur5-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit', 'torque', 'clearance'], 1 obstacles, far (passive excursion 0.923)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.253, wrist_3_joint: 0.242}
horizon: 2.29
start:
  shoulder_pan_joint: [-0.176, 0.0]
  shoulder_lift_joint: [-1.6519, 0.0]
  elbow_joint: [1.2473, 0.0]
  wrist_1_joint: [-1.699, 0.0]
  wrist_2_joint: [-1.845, 0.0]
  wrist_3_joint: [0.3562, 0.0]
goal:
  shoulder_pan_joint: [-0.31917301459083497, -0.09271380476766931]
  shoulder_lift_joint: [-1.483937442305683, 0.04233185122705055]
  elbow_joint: [1.1009745178129366, -0.07177550356767162]
  wrist_1_joint: [-0.7763946903990189, 0.6362779944656783]
  wrist_2_joint: [-1.627683659013899, 0.14132426337928064]
  wrist_3_joint: [0.35775279220695383, -0.0036498380793866347]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: elbow_joint, quantity: torque, lower: -14.898603134124745, upper: -14.276797836936781}
- distance: [all, ball]
  lower: 0.0937
obstacles:
- name: ball
  shape: sphere
  radius: 0.071
  position: [-0.2603080393311281, 0.07358161165067098, 0.06411125334321227]
solver: {tolerance: 1.0e-06}
