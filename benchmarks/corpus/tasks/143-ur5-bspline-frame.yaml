# corpus task 143-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['velocity'], 0 obstacles, far (passive excursion 0.974)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.004, wrist_3_joint: 0.021}
horizon: 1.65
start:
  shoulder_pan_joint: [-0.823, 0.0]
  shoulder_lift_joint: [-1.5725, 0.0]
  elbow_joint: [1.7814, 0.0]
  wrist_1_joint: [-1.4304, 0.0]
  wrist_2_joint: [-1.6452, 0.0]
  wrist_3_joint: [0.1241, 0.0]
goal:
  frame: tool0
  position: [0.14793360771043274, 0.0851849211893401, 0.303258929599724]
  axes: [x, y, z]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -0.9530552088548313, upper: 0.9530552088548313}
solver: {tolerance: 0.0001}
