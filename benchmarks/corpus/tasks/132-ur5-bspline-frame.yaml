# corpus task 132-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, far (passive excursion 1.581)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.99
start:
  shoulder_pan_joint: [0.9012, 0.0]
  shoulder_lift_joint: [-1.791, 0.0]
  elbow_joint: [1.6917, 0.0]
  wrist_1_joint: [-1.2195, 0.0]
  wrist_2_joint: [-1.8664, 0.0]
  wrist_3_joint: [-0.0188, 0.0]
goal:
  frame: tool0
  position: [0.07752734766378525, 0.25339505477755464, 0.3202150769939888]
  axes: [x, y, z]
control: {basis: bspline, knots: 5}
solver: {tolerance: 1.0e-06}
