# corpus task 077-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['acceleration', 'position'], 0 obstacles, swing-up (passive excursion 4.001)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 1.93
start:
  joint1: [-0.0484, 0.0]
  joint2: [0.1285, 0.0]
goal:
  joint1: [2.74040042173991, 0.5885038107064312]
  joint2: [0.03970046826434706, -0.09333404766201989]
control: {basis: bspline, knots: 7}
bounds:
- {joint: joint2, quantity: acceleration, lower: -0.39165740145887473, upper: 1.481805120129706}
- {joint: joint2, quantity: position, lower: 0.03543097250825227, upper: 0.1567420256986186}
solver: {tolerance: 0.0001}
