# corpus task 212-pendubot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 3.116)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.031}
horizon: 3.41
start:
  joint1: [-0.1774, 0.0]
  joint2: [-0.0739, 0.0]
goal:
  joint1: [-2.8228879304605257, -1.1294641754118273]
  joint2: [-0.4217612053328487, 1.1482149740833436]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint1, quantity: torque, lower: -0.029281677600991637, upper: 0.6592088335888023}
solver: {tolerance: 1.0e-06}
