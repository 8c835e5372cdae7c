# corpus task 066-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'acceleration'], 0 obstacles, near (passive excursion 0.193)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.189}
horizon: 1.94
start:
  cart: [-0.1951, 0.0]
  pendulum: [-1.7941, 0.0]
goal:
  cart: [-0.2583850952806355, -0.01235532986520462]
  pendulum: [-1.600875570310863, 0.04939238018755218]
control: {basis: bspline, knots: 7}
bounds:
- {joint: cart, quantity: torque, lower: -4.135984738393455, upper: 1.8403718311198949}
- {joint: cart, quantity: acceleration, lower: -1.8983084642588994, upper: 1.0484340003915635}
solver: {tolerance: 1.0e-06}
