# corpus task 046-pr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['position', 'urdf_limit'], 0 obstacles, near (passive excursion 0.295)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.111}
horizon: 1.86
start:
  cart: [-0.2772, 0.0]
  pendulum: [-1.6855, 0.0]
goal:
  frame: tip
  position: [-4.034188428669835, 0.0, -0.1995091821156581]
  axes: [x, z]
control: {basis: bspline, knots: 8}
bounds:
- {joint: pendulum, quantity: position, lower: -1.7373332378196769, upper: -1.3386258852942676}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
