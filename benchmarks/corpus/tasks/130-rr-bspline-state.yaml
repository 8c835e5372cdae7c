# corpus task 130-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['position', 'urdf_limit'], 0 obstacles, near (passive excursion 0.06)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.104}
horizon: 1.19
start:
  shoulder: [-0.5949, 0.0]
  elbow: [-0.3965, 0.0]
goal:
  shoulder: [-0.6551389744495453, -0.04292054372483632]
  elbow: [-0.14225331271760228, 0.2154420044478941]
control: {basis: bspline, knots: 6}
bounds:
- {joint: elbow, quantity: position, lower: -0.43263527885184433, upper: -0.10611803386575797}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
