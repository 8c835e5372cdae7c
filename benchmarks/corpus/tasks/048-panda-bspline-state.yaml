# corpus task 048-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 5.565)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
horizon: 1.76
start:
  panda_joint1: [-0.9757, 0.0]
  panda_joint2: [-0.2439, 0.0]
  panda_joint3: [1.5295, 0.0]
  panda_joint4: [-0.6803, 0.0]
  panda_joint5: [-0.6604, 0.0]
  panda_joint6: [2.8598, 0.0]
  panda_joint7: [-1.1743, 0.0]
  panda_finger_joint1: [0.0147, 0.0]
  panda_finger_joint2: [0.0112, 0.0]
goal:
  panda_joint1: [-1.030703717320887, -0.13998077432345338]
  panda_joint2: [-0.31672986500895134, -0.11066072304805427]
  panda_joint3: [1.228250678576874, -0.24392396731492277]
  panda_joint4: [-5.061804192103393, 6.359900502139096]
  panda_joint5: [-0.920892390467171, -0.1139940428704212]
  panda_joint6: [2.7472885570922227, -0.31873696655660655]
  panda_joint7: [-1.0246134614863047, 0.1330342048857448]
  panda_finger_joint1: [0.016430124292860594, 0.000723377598619524]
  panda_finger_joint2: [0.011472108003664265, -0.0007401218922201165]
control: {basis: bspline, knots: 8}
bounds:
- {joint: panda_finger_joint1, quantity: position, lower: 0.014519856457064783, upper: 0.01661026783579581}
- {joint: panda_finger_joint2, quantity: torque, lower: -0.04741037870665602, upper: 0.32226662970006237}
solver: {tolerance: 1.0e-06}
