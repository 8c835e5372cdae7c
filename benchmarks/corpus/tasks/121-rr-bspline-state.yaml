# corpus task 121-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds none, 0 obstacles, near (passive excursion 0.288)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.143}
horizon: 2.17
start:
  shoulder: [-0.7337, 0.0]
  elbow: [-0.1874, 0.0]
goal:
  shoulder: [-1.0212882069861569, -0.03139771295480629]
  elbow: [1.6939366798858178, 1.4266758960861579]
control: {basis: bspline, knots: 4}
solver: {tolerance: 1.0e-06}
