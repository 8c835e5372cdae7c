# corpus task 207-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity'], 0 obstacles, far (passive excursion 0.534)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.43
start:
  cart: [-0.091, 0.0]
  pendulum: [-1.6038, 0.0]
goal:
  cart: [-1.0670214079669835, -1.765385569918002]
  pendulum: [-1.1041498775503542, -1.1412430648827616]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -2.309555544243018, upper: 2.309555544243018}
solver: {tolerance: 0.0001}
