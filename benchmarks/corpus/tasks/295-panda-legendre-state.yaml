# corpus task 295-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds none, 0 obstacles, near (passive excursion 0.033)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.244}
horizon: 1.76
start:
  panda_joint1: [0.5952, 0.0]
  panda_joint2: [0.2654, 0.0]
  panda_joint3: [1.6519, 0.0]
  panda_joint4: [-2.4677, 0.0]
  panda_joint5: [-1.1385, 0.0]
  panda_joint6: [1.2908, 0.0]
  panda_joint7: [-1.1578, 0.0]
  panda_finger_joint1: [0.0101, 0.0]
  panda_finger_joint2: [0.0225, 0.0]
goal:
  panda_joint1: [1.1269507983685816, 0.6457665302975025]
  panda_joint2: [-0.47578303164036445, -0.6546018208312959]
  panda_joint3: [2.2456188961404195, 0.9069244807001008]
  panda_joint4: [-2.092671229594809, 0.7190609535776616]
  panda_joint5: [-1.0304939161919264, 0.3157521215730118]
  panda_joint6: [1.0821342228474342, -0.22135786093180487]
  panda_joint7: [-1.1909210272966655, -0.010063449114003635]
  panda_finger_joint1: [0.008997727836343526, -0.0014942968428397643]
  panda_finger_joint2: [0.022058342066902326, -0.00539908840089738]
control: {basis: legendre, degree: 6}
solver: {tolerance: 1.0e-05}
