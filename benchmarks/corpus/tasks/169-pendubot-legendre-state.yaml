# corpus task 169-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds none, 0 obstacles, swing-up (passive excursion 2.685)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.065}
horizon: 2.67
start:
  joint1: [0.1974, 0.0]
  joint2: [-0.0562, 0.0]
goal:
  joint1: [3.1469620377628345, 2.931862301391401]
  joint2: [0.46923801997824377, -2.61289812955921]
control: {basis: legendre, degree: 5}
solver: {tolerance: 0.0001}
