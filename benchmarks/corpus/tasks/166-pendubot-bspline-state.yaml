# corpus task 166-pendubot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 4.843)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.007}
horizon: 3.72
start:
  joint1: [0.0415, 0.0]
  joint2: [-0.0489, 0.0]
goal:
  joint1: [1.216905277670406, 0.15683676238967742]
  joint2: [-4.203792112787618, 0.8326042452267579]
control: {basis: bspline, knots: 6}
bounds:
- {joint: joint1, quantity: acceleration, lower: -0.5297448253959863, upper: 0.7569959275077226}
solver: {tolerance: 1.0e-06}
