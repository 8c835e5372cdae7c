# corpus task 120-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.771)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.066}
horizon: 3.96
start:
  joint1: [0.1962, 0.0]
  joint2: [-0.2581, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.1136898732248694, -0.10324661442948865]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 5}
bounds:
- {joint: joint2, quantity: acceleration, lower: -2.2192839197165632, upper: 4.937875985669042}
solver: {tolerance: 1.0e-06}
