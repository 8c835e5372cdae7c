# corpus task 283-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'position'], 0 obstacles, swing-up (passive excursion 3.711)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 2.56
start:
  joint1: [-0.0457, 0.0]
  joint2: [-0.2034, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.12021104331940091, 0.0038489272487710405]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 7}
bounds:
- {joint: all, quantity: velocity, lower: -9.255743892365395, upper: 9.255743892365395}
- {joint: joint2, quantity: position, lower: -2.8566805406977953, upper: 0.038383383797992526}
solver: {tolerance: 1.0e-05}
