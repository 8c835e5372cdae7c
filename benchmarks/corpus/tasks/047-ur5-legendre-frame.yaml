# corpus task 047-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds none, 0 obstacles, swing-up (passive excursion 4.898)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.172}
horizon: 2.63
start:
  shoulder_pan_joint: [-0.229, 0.0]
  shoulder_lift_joint: [-1.8564, 0.0]
  elbow_joint: [1.6445, 0.0]
  wrist_1_joint: [-1.5462, 0.0]
  wrist_2_joint: [-1.3367, 0.0]
  wrist_3_joint: [-0.2963, 0.0]
goal:
  frame: tool0
  position: [0.18098766015686518, 0.20526006268339048, -0.09415080163687937]
  axes: [x, y, z]
control: {basis: legendre, degree: 6}
solver: {tolerance: 1.0e-06}
