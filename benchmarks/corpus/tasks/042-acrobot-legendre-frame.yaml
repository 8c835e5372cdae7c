# corpus task 042-acrobot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds none, 0 obstacles, swing-up (passive excursion 3.946)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 1.77
start:
  joint1: [0.143, 0.0]
  joint2: [0.1612, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.02699452013136612, -0.23007133601758106]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 4}
solver: {tolerance: 1.0e-05}
