# corpus task 315-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds none, 0 obstacles, far (passive excursion 1.548)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.012}
horizon: 1.93
start:
  panda_joint1: [1.5881, 0.0]
  panda_joint2: [-0.4931, 0.0]
  panda_joint3: [0.9084, 0.0]
  panda_joint4: [-1.2681, 0.0]
  panda_joint5: [0.6773, 0.0]
  panda_joint6: [2.2122, 0.0]
  panda_joint7: [0.7706, 0.0]
  panda_finger_joint1: [0.0173, 0.0]
  panda_finger_joint2: [0.0166, 0.0]
goal:
  panda_joint1: [1.1968428789217889, -0.27162042453838203]
  panda_joint2: [-0.5237147259495231, -0.006792548046899091]
  panda_joint3: [1.531512381509262, 0.5064429771784609]
  panda_joint4: [-1.0650302866277688, 0.09287300651296211]
  panda_joint5: [1.2696652240316337, 0.29809871579080804]
  panda_joint6: [2.3836803124845067, 0.23061563501338275]
  panda_joint7: [2.253011351495801, -0.4523412158460689]
  panda_finger_joint1: [0.017096115457150084, 7.798779611615915e-05]
  panda_finger_joint2: [0.019164659057759915, 0.0019236657747198904]
control: {basis: bspline, knots: 5}
solver: {tolerance: 0.0001}
