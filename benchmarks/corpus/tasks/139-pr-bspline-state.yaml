# corpus task 139-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'acceleration'], 0 obstacles, near (passive excursion 0.363)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.036}
horizon: 2.08
start:
  cart: [0.1143, 0.0]
  pendulum: [-1.8574, 0.0]
goal:
  cart: [0.07437617005115085, 0.03901296838901674]
  pendulum: [-1.571469771041236, 0.16718520543204274]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: velocity, lower: -1.064413672103007, upper: 1.064413672103007}
- {joint: cart, quantity: acceleration, lower: -1.1107322759831852, upper: 2.0661297505396368}
solver: {tolerance: 1.0e-05}
