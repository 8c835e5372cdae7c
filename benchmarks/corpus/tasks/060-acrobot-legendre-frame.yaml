# corpus task 060-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position', 'acceleration', 'velocity'], 0 obstacles, swing-up (passive excursion 4.414)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.033}
horizon: 2.11
start:
  joint1: [-0.0343, 0.0]
  joint2: [0.275, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.15208062808571673, -0.12822879755888106]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 7}
bounds:
- {joint: joint2, quantity: position, lower: -8.263885097619225, upper: 0.6792073776294373}
- {joint: joint2, quantity: acceleration, lower: -24.590214985019774, upper: 1.9953767014560782}
- {joint: all, quantity: velocity, lower: -15.505549195068424, upper: 15.505549195068424}
solver: {tolerance: 1.0e-05}
