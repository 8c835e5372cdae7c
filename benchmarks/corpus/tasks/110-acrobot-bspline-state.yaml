# corpus task 110-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position', 'acceleration'], 0 obstacles, swing-up (passive excursion 4.898)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.012}
horizon: 3.54
start:
  joint1: [-0.0441, 0.0]
  joint2: [0.1698, 0.0]
goal:
  joint1: [3.290867418598495, -0.2168879146009135]
  joint2: [6.113213274009396, 2.5184110619305136]
control: {basis: bspline, knots: 6}
bounds:
- {joint: joint2, quantity: position, lower: -0.832343771547843, upper: 6.711540629671246}
- {joint: joint2, quantity: acceleration, lower: -16.1691936479901, upper: 6.601222266493157}
solver: {tolerance: 0.0001}
