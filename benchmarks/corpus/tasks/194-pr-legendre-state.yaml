# corpus task 194-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, far (passive excursion 0.879)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 2.14
start:
  cart: [0.2774, 0.0]
  pendulum: [-1.4205, 0.0]
goal:
  cart: [5.289180041763326, 4.979242131358814]
  pendulum: [-2.2999480598860806, -1.0957414305771502]
control: {basis: legendre, degree: 6}
solver: {tolerance: 1.0e-05}
