# corpus task 023-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'position'], 0 obstacles, far (passive excursion 1.277)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 2.04
start:
  cart: [-0.0107, 0.0]
  pendulum: [-1.6365, 0.0]
goal:
  cart: [-3.1712565295943023, -1.4768278074932093]
  pendulum: [-1.762695234836868, 8.0634389117968]
control: {basis: bspline, knots: 4}
bounds:
- {joint: cart, quantity: torque, lower: -22.664700000646185, upper: 11.117628994354778}
- {joint: pendulum, quantity: position, lower: -3.19637830834385, upper: -0.07404425163423989}
solver: {tolerance: 1.0e-06}
