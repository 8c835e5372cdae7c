# corpus task 084-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.181)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.037}
horizon: 1.14
start:
  cart: [0.212, 0.0]
  pendulum: [-1.6529, 0.0]
goal:
  cart: [0.19394837142481186, -0.0533601438101322]
  pendulum: [-1.5082733748867925, 0.14314148346026426]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
