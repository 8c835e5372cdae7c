# corpus task 088-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds none, 0 obstacles, swing-up (passive excursion 3.941)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.37
start:
  joint1: [-0.1661, 0.0]
  joint2: [0.1085, 0.0]
goal:
  joint1: [-2.261081808799743, 0.011825797491940654]
  joint2: [-2.620477270434534, -1.4261281116839477]
control: {basis: bspline, knots: 4}
solver: {tolerance: 1.0e-06}
