# corpus task 301-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.129)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.178}
horizon: 1.71
start:
  cart: [0.0918, 0.0]
  pendulum: [-1.5118, 0.0]
goal:
  cart: [0.7596500663648614, 1.2286073799065078]
  pendulum: [-1.6411178976787504, -0.07078485290444816]
control: {basis: legendre, degree: 3}
solver: {tolerance: 1.0e-06}
