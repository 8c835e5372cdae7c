# corpus task 044-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 3.742)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.09}
horizon: 2.57
start:
  joint1: [0.2113, 0.0]
  joint2: [-0.2247, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.11185018183004118, 0.13033310539864668]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: velocity, lower: -7.151095019135073, upper: 7.151095019135073}
solver: {tolerance: 1.0e-06}
