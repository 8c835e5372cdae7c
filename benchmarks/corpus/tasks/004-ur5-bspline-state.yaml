# corpus task 004-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.48)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.123, wrist_3_joint: 0.031}
horizon: 2.53
start:
  shoulder_pan_joint: [-0.2939, 0.0]
  shoulder_lift_joint: [-1.2256, 0.0]
  elbow_joint: [1.3516, 0.0]
  wrist_1_joint: [-1.8205, 0.0]
  wrist_2_joint: [-1.6426, 0.0]
  wrist_3_joint: [-0.798, 0.0]
goal:
  shoulder_pan_joint: [0.0970167619565113, 0.19094979099506007]
  shoulder_lift_joint: [-1.6276648247836802, -0.12669622577939116]
  elbow_joint: [1.6916546850241025, 0.21131804441552463]
  wrist_1_joint: [-0.3401301100975245, 0.6692340716805584]
  wrist_2_joint: [-1.6380351208711135, 0.11909972205745746]
  wrist_3_joint: [-0.8442870066408914, -0.22321720920335925]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
