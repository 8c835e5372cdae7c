# corpus task 063-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['position', 'velocity'], 0 obstacles, swing-up (passive excursion 2.157)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.14, wrist_3_joint: 0.187}
horizon: 2.96
start:
  shoulder_pan_joint: [0.2106, 0.0]
  shoulder_lift_joint: [-1.4206, 0.0]
  elbow_joint: [1.6018, 0.0]
  wrist_1_joint: [-1.8105, 0.0]
  wrist_2_joint: [-1.332, 0.0]
  wrist_3_joint: [0.4025, 0.0]
goal:
  shoulder_pan_joint: [0.24986599146911878, 0.48024299540088594]
  shoulder_lift_joint: [-1.4797179595938783, -0.28206658692188885]
  elbow_joint: [1.0477506642052283, -0.32908719617061705]
  wrist_1_joint: [0.3464315787141298, 0.8202849566581528]
  wrist_2_joint: [2.0653765182748067, 2.2014822219277628]
  wrist_3_joint: [0.31558322069372363, -0.007305311522280688]
control: {basis: legendre, degree: 4}
bounds:
- {joint: wrist_2_joint, quantity: position, lower: -1.4256947653132117, upper: 2.1590712835880184}
- {joint: all, quantity: velocity, lower: -2.7177085731250648, upper: 2.7177085731250648}
solver: {tolerance: 1.0e-05}
