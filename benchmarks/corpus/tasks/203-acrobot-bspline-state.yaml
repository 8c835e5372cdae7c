# corpus task 203-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 3.996)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.56
start:
  joint1: [0.0713, 0.0]
  joint2: [-0.2871, 0.0]
goal:
  joint1: [-3.287823927698931, -0.11914904623400337]
  joint2: [0.365197554409211, 0.0751215101777534]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -10.306732426898058, upper: 10.306732426898058}
solver: {tolerance: 1.0e-06}
