# corpus task 232-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 2.239)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.045}
horizon: 3.26
start:
  joint1: [0.1957, 0.0]
  joint2: [0.1861, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.030420933114032902, -0.2516341418344601]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint1, quantity: acceleration, lower: -1.7525736391176965, upper: 8.384994251589786}
- {joint: joint1, quantity: torque, lower: -0.6802715469754836, upper: 0.06051919921862681}
solver: {tolerance: 1.0e-05}
