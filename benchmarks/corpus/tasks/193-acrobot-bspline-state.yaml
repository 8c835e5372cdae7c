# corpus task 193-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position', 'velocity'], 0 obstacles, swing-up (passive excursion 4.077)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.048}
horizon: 3.52
start:
  joint1: [-0.0356, 0.0]
  joint2: [0.0047, 0.0]
goal:
  joint1: [-4.009477357515634, 0.17622809427066777]
  joint2: [2.764466919370203, 0.7434906451873193]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint1, quantity: position, lower: -4.355707615413086, upper: 0.207679900320329}
- {joint: all, quantity: velocity, lower: -9.597233195518342, upper: 9.597233195518342}
solver: {tolerance: 1.0e-06}
