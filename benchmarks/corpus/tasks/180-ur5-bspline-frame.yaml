# corpus task 180-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.189)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.145, wrist_3_joint: 0.131}
horizon: 2.49
start:
  shoulder_pan_joint: [0.2617, 0.0]
  shoulder_lift_joint: [-1.6274, 0.0]
  elbow_joint: [1.2585, 0.0]
  wrist_1_joint: [-1.5738, 0.0]
  wrist_2_joint: [-1.7054, 0.0]
  wrist_3_joint: [-0.1521, 0.0]
goal:
  frame: tool0
  position: [0.5725317493215004, -0.24259814044331615, 0.2905129806787376]
  axes: [x, y]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
