# corpus task 231-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position'], 0 obstacles, swing-up (passive excursion 2.339)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.094}
horizon: 2.78
start:
  joint1: [-0.2111, 0.0]
  joint2: [-0.0193, 0.0]
goal:
  joint1: [-4.713067107735282, -4.029563125660441]
  joint2: [0.5060399628434048, 2.9132870260485175]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint1, quantity: position, lower: -5.215730994904106, upper: 0.29156388716882503}
solver: {tolerance: 1.0e-06}
