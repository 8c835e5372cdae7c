# corpus task 114-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.697)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.14
start:
  joint1: [0.0591, 0.0]
  joint2: [0.1834, 0.0]
goal:
  joint1: [2.3831812932099408, 1.1469701918744972]
  joint2: [9.479124105067427, 2.457333400380127]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint2, quantity: acceleration, lower: -4.121891227033076, upper: 8.425018594118956}
solver: {tolerance: 1.0e-06}
