# corpus task 012-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.465)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
horizon: 2.8
start:
  shoulder_pan_joint: [0.3786, 0.0]
  shoulder_lift_joint: [-1.624, 0.0]
  elbow_joint: [1.218, 0.0]
  wrist_1_joint: [-1.3672, 0.0]
  wrist_2_joint: [-1.506, 0.0]
  wrist_3_joint: [-0.8354, 0.0]
goal:
  frame: tool0
  position: [-0.10729715499525469, 0.07293835015884058, 0.2121275371826837]
  axes: [x, y]
control: {basis: bspline, knots: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
