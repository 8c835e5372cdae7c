# corpus task 235-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.373)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.082}
horizon: 1.9
start:
  cart: [0.2962, 0.0]
  pendulum: [-1.8089, 0.0]
goal:
  cart: [-1.041356049831935, 1.4629809819256698]
  pendulum: [-1.9623892515672146, -0.9010922840357594]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
