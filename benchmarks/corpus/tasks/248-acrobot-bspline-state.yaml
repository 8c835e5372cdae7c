# corpus task 248-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'acceleration'], 0 obstacles, swing-up (passive excursion 4.34)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.027}
horizon: 1.91
start:
  joint1: [-0.176, 0.0]
  joint2: [0.1896, 0.0]
goal:
  joint1: [-3.668158262103114, -0.011309119927553068]
  joint2: [-0.09229217020969553, -0.23512884994029223]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: velocity, lower: -13.089991004308665, upper: 13.089991004308665}
- {joint: joint2, quantity: acceleration, lower: -1.7017257701914872, upper: 1.0238660716980497}
solver: {tolerance: 1.0e-06}
