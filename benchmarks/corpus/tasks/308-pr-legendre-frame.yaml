# corpus task 308-pr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['acceleration', 'velocity'], 0 obstacles, near (passive excursion 0.272)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.027}
horizon: 1.14
start:
  cart: [-0.0733, 0.0]
  pendulum: [-1.7939, 0.0]
goal:
  frame: tip
  position: [0.3804468408705892, 0.0, -0.1972023233569122]
  axes: [x, z]
control: {basis: legendre, degree: 6}
bounds:
- {joint: cart, quantity: acceleration, lower: -0.7130743731115958, upper: 4.42441815191864}
- {joint: all, quantity: velocity, lower: -1.2936202884262435, upper: 1.2936202884262435}
solver: {tolerance: 1.0e-06}
