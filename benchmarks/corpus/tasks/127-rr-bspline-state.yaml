# corpus task 127-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, far (passive excursion 1.336)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.263}
horizon: 2.39
start:
  shoulder: [0.4161, 0.0]
  elbow: [-1.2304, 0.0]
goal:
  shoulder: [-4.289301745429796, -2.8805252502123033]
  elbow: [0.10576649487525763, 0.17668744187715976]
control: {basis: bspline, knots: 7}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.9369922099340561, upper: 0.040127648569514056}
solver: {tolerance: 1.0e-06}
