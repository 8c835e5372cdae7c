# corpus task 298-pendubot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds none, 0 obstacles, swing-up (passive excursion 7.257)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.63
start:
  joint1: [-0.1664, 0.0]
  joint2: [0.2047, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.25511760892585467, 0.020007660623521606]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-06}
