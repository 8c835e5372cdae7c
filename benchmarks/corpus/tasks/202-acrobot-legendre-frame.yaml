# corpus task 202-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'position'], 0 obstacles, swing-up (passive excursion 3.958)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.038}
horizon: 1.8
start:
  joint1: [0.0837, 0.0]
  joint2: [-0.169, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.04858494061612334, -0.1999753916191735]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: velocity, lower: -11.620961741456936, upper: 11.620961741456936}
- {joint: joint1, quantity: position, lower: -0.6102261509305609, upper: 4.73549495505519}
solver: {tolerance: 1.0e-06}
