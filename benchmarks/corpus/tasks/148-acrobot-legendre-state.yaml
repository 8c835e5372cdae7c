# corpus task 148-acrobot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 4.639)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.028}
horizon: 3.76
start:
  joint1: [0.0722, 0.0]
  joint2: [0.0242, 0.0]
goal:
  joint1: [3.857778175024892, -0.2009544209161811]
  joint2: [-9.228260300248962, -5.415350201984221]
control: {basis: legendre, degree: 7}
bounds:
- {joint: joint2, quantity: acceleration, lower: -2.424566549488752, upper: -0.5029647035948901}
solver: {tolerance: 0.0001}
