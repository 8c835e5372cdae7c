# corpus task 259-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['acceleration'], 0 obstacles, near (passive excursion 0.107)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.226}
horizon: 2.21
start:
  cart: [0.1204, 0.0]
  pendulum: [-1.439, 0.0]
goal:
  cart: [-0.44472859203584714, -0.28088214065739214]
  pendulum: [-1.546376721331343, -0.045600378014827754]
control: {basis: bspline, knots: 4}
bounds:
- {joint: cart, quantity: acceleration, lower: -1.0490892973149446, upper: 0.44521913139274305}
solver: {tolerance: 1.0e-05}
