# corpus task 299-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, far (passive excursion 0.933)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.088}
horizon: 3.37
start:
  joint1: [-0.0373, 0.0]
  joint2: [-0.1948, 0.0]
goal:
  joint1: [28.796892890025138, 17.437018703645705]
  joint2: [0.13530522765741715, -0.8743673939125032]
control: {basis: legendre, degree: 7}
bounds:
- {joint: joint1, quantity: torque, lower: -0.2667145186324208, upper: 1.6610710632253742}
solver: {tolerance: 1.0e-06}
