# corpus task 035-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds none, 0 obstacles, near (passive excursion 0.053)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.02}
horizon: 1.24
start:
  shoulder: [-0.1663, 0.0]
  elbow: [-1.013, 0.0]
goal:
  shoulder: [-0.11305891677772169, 0.05467535959524564]
  elbow: [-1.2586763963769845, -0.2765796722967323]
control: {basis: bspline, knots: 4}
solver: {tolerance: 0.0001}
