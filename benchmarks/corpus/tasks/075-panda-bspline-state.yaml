# corpus task 075-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds none, 0 obstacles, near (passive excursion 0.238)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.159}
horizon: 2.58
start:
  panda_joint1: [-0.4336, 0.0]
  panda_joint2: [0.6731, 0.0]
  panda_joint3: [0.0072, 0.0]
  panda_joint4: [-1.128, 0.0]
  panda_joint5: [0.7734, 0.0]
  panda_joint6: [2.7874, 0.0]
  panda_joint7: [0.6131, 0.0]
  panda_finger_joint1: [0.0231, 0.0]
  panda_finger_joint2: [0.0173, 0.0]
goal:
  panda_joint1: [-1.01611821545369, -0.306191631269294]
  panda_joint2: [0.3534645269083668, -0.10544775363557153]
  panda_joint3: [0.18067993200653995, -0.04641471542319732]
  panda_joint4: [-1.4035948339358182, -0.3105619930800682]
  panda_joint5: [1.3193938734671127, 0.08123274816697162]
  panda_joint6: [2.3521458859888096, -0.366811584635481]
  panda_joint7: [0.8514010026588349, 0.01003758822755968]
  panda_finger_joint1: [0.02727270751573907, 0.0009858194505937739]
  panda_finger_joint2: [0.015243670647101769, -0.0012012418799145182]
control: {basis: bspline, knots: 8}
solver: {tolerance: 0.0001}
