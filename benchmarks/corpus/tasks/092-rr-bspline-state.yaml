# corpus task 092-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'urdf_limit'], 0 obstacles, far (passive excursion 1.137)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.31
start:
  shoulder: [-0.6081, 0.0]
  elbow: [-1.2632, 0.0]
goal:
  shoulder: [-1.2370209183501302, -0.489787298624671]
  elbow: [-0.12598941788426563, 0.9036967439046387]
control: {basis: bspline, knots: 8}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -3.9954634192616902, upper: 6.494980248263645}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
