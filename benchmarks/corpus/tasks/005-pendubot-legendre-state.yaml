# corpus task 005-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position', 'acceleration'], 0 obstacles, swing-up (passive excursion 5.469)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 2.75
start:
  joint1: [-0.1933, 0.0]
  joint2: [-0.1267, 0.0]
goal:
  joint1: [2.729424452699155, 2.227659137001848]
  joint2: [-5.59592150738053, -2.0724423055718995]
control: {basis: legendre, degree: 6}
bounds:
- {joint: joint1, quantity: position, lower: -0.3135121847681426, upper: 2.848527304405911}
- {joint: joint1, quantity: acceleration, lower: -0.6215348245749145, upper: 1.2747581671296462}
solver: {tolerance: 1.0e-05}
