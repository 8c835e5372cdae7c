# corpus task 256-pendubot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 2.449)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.093}
horizon: 2.08
start:
  joint1: [-0.0953, 0.0]
  joint2: [-0.0771, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.04650272096784834, -0.11392013636446893]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: velocity, lower: -4.479035167901343, upper: 4.479035167901343}
solver: {tolerance: 0.0001}
