# corpus task 278-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'velocity'], 0 obstacles, far (passive excursion 1.438)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.01}
horizon: 1.44
start:
  cart: [0.2294, 0.0]
  pendulum: [-1.2742, 0.0]
goal:
  cart: [-4.244782820171883, -1.9114271785323185]
  pendulum: [-1.3237046197436042, 0.9791096946747934]
control: {basis: legendre, degree: 4}
bounds:
- {joint: cart, quantity: torque, lower: -45.59119159588053, upper: 24.92054729741521}
- {joint: all, quantity: velocity, lower: -8.121943453183572, upper: 8.121943453183572}
solver: {tolerance: 1.0e-05}
