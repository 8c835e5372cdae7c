# corpus task 001-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 7.237)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.03}
horizon: 3.87
start:
  joint1: [-0.131, 0.0]
  joint2: [0.1031, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.10973209013850996, -0.2186543793829624]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 5}
bounds:
- {joint: joint1, quantity: torque, lower: -0.38918086023585186, upper: 0.5438802651037214}
solver: {tolerance: 1.0e-06}
