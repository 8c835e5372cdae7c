# corpus task 003-pendubot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 6.374)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.088}
horizon: 2.79
start:
  joint1: [-0.087, 0.0]
  joint2: [-0.1088, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.22223574995922815, -0.16455009183402794]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 4}
bounds:
- {joint: joint1, quantity: torque, lower: -0.20954949932218875, upper: 0.7941986533209773}
- {joint: joint1, quantity: acceleration, lower: 0.5375445328923052, upper: 2.059390861709367}
solver: {tolerance: 0.0001}
