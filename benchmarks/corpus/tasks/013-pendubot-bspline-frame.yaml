# corpus task 013-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 4.239)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.013}
horizon: 2.79
start:
  joint1: [-0.0493, 0.0]
  joint2: [0.1104, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.018952804666447477, -0.0704854539762711]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -12.831006362384308, upper: 12.831006362384308}
solver: {tolerance: 1.0e-06}
