# corpus task 134-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.128)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.024}
horizon: 3.17
start:
  joint1: [-0.0062, 0.0]
  joint2: [0.1821, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.06248832697662265, -0.2550384017213649]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 6}
bounds:
- {joint: joint1, quantity: acceleration, lower: -0.620001091862745, upper: 4.272771896165719}
solver: {tolerance: 1.0e-06}
