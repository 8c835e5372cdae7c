# corpus task 189-pendubot-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds none, 0 obstacles, swing-up (passive excursion 4.516)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.06}
horizon: 2.59
start:
  joint1: [0.0989, 0.0]
  joint2: [-0.0244, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.0677940352792826, -0.15647408507365573]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: bspline, knots: 4}
solver: {tolerance: 0.0001}
