# corpus task 179-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, near (passive excursion 0.027)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.103}
horizon: 2.15
start:
  shoulder: [0.1648, 0.0]
  elbow: [-0.641, 0.0]
goal:
  shoulder: [0.1876653790223186, -0.04299013204489255]
  elbow: [-0.6288845116563636, 0.06507641550040018]
control: {basis: bspline, knots: 8}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.04241576289748919, upper: 0.032603679860924314}
solver: {tolerance: 1.0e-06}
