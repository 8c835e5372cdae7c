# corpus task 262-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position', 'acceleration'], 0 obstacles, swing-up (passive excursion 5.381)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.049}
horizon: 3.31
start:
  joint1: [-0.1233, 0.0]
  joint2: [0.0669, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.03131991838775974, -0.2327025569385156]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 8}
bounds:
- {joint: joint1, quantity: position, lower: -0.2999489491331706, upper: 2.5436090563598426}
- {joint: joint1, quantity: acceleration, lower: -0.13702520607208518, upper: 1.0769728072572857}
solver: {tolerance: 1.0e-05}
