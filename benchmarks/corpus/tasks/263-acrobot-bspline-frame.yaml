# corpus task 263-acrobot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 5.263)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.006}
horizon: 2.2
start:
  joint1: [0.0271, 0.0]
  joint2: [0.1326, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.2995149986296077, 0.050650186658015094]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 6}
bounds:
- {joint: joint2, quantity: torque, lower: -0.08004912786037026, upper: 0.16993784720199817}
- {joint: joint2, quantity: acceleration, lower: -0.32237164495871634, upper: 0.45761515019089705}
solver: {tolerance: 1.0e-06}
