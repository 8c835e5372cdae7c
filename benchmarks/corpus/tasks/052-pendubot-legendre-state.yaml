# corpus task 052-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.086)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.87
start:
  joint1: [0.0005, 0.0]
  joint2: [0.0236, 0.0]
goal:
  joint1: [1.1985268829352647, 0.3715424053544187]
  joint2: [2.0039063831620956, -0.40904532729979953]
control: {basis: legendre, degree: 5}
bounds:
- {joint: joint1, quantity: acceleration, lower: -0.5409364356536646, upper: 0.4174058787133206}
solver: {tolerance: 1.0e-06}
