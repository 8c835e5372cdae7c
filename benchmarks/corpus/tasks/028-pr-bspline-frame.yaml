# corpus task 028-pr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'torque'], 0 obstacles, near (passive excursion 0.101)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.23}
horizon: 1.08
start:
  cart: [-0.0964, 0.0]
  pendulum: [-1.345, 0.0]
goal:
  frame: tip
  position: [-0.5694752251699946, 0.0, -0.19843657756730995]
  axes: [x, z]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: velocity, lower: -0.7405100874090658, upper: 0.7405100874090658}
- {joint: cart, quantity: torque, lower: -14.389713878463112, upper: 7.637565229465217}
solver: {tolerance: 1.0e-06}
