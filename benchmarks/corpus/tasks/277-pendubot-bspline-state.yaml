# corpus task 277-pendubot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.259)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 1.87
start:
  joint1: [0.149, 0.0]
  joint2: [-0.1706, 0.0]
goal:
  joint1: [0.26448815806293835, 0.13264627343469856]
  joint2: [-3.383453421571254, -0.04914775743980923]
control: {basis: bspline, knots: 8}
bounds:
- {joint: joint1, quantity: acceleration, lower: -0.14013702866419886, upper: 0.27630667154579774}
solver: {tolerance: 1.0e-06}
