# corpus task 159-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['position'], 0 obstacles, far (passive excursion 1.265)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.132, wrist_3_joint: 0.169}
horizon: 2.36
start:
  shoulder_pan_joint: [0.9232, 0.0]
  shoulder_lift_joint: [-1.8378, 0.0]
  elbow_joint: [1.4332, 0.0]
  wrist_1_joint: [-1.8109, 0.0]
  wrist_2_joint: [-1.6621, 0.0]
  wrist_3_joint: [-0.981, 0.0]
goal:
  shoulder_pan_joint: [1.35038393421301, 0.30546104209520525]
  shoulder_lift_joint: [-2.0885430979519666, -0.11928679424655551]
  elbow_joint: [1.5327498402980975, 0.18561874573268086]
  wrist_1_joint: [-0.5455232770534904, 0.828826324365332]
  wrist_2_joint: [-1.932392023994981, -0.20805516885641587]
  wrist_3_joint: [-0.9502579587584927, 0.0045557328870888085]
control: {basis: bspline, knots: 4}
bounds:
- {joint: shoulder_lift_joint, quantity: position, lower: -2.1583397245148475, upper: -1.768003373437119}
solver: {tolerance: 0.0001}
