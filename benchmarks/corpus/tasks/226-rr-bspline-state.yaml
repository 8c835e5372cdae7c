# corpus task 226-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['position'], 0 obstacles, far (passive excursion 0.832)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.86
start:
  shoulder: [0.2954, 0.0]
  elbow: [-1.3355, 0.0]
goal:
  shoulder: [-0.19410631178029594, -0.38422435040937314]
  elbow: [-0.5036776159426308, 0.7669918707309282]
control: {basis: bspline, knots: 5}
bounds:
- {joint: elbow, quantity: position, lower: -1.3768480403442955, upper: -0.46233141606258266}
solver: {tolerance: 1.0e-06}
