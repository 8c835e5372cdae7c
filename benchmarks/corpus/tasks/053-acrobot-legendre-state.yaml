# corpus task 053-acrobot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 3.953)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.79
start:
  joint1: [0.0586, 0.0]
  joint2: [0.1728, 0.0]
goal:
  joint1: [2.824830494925797, 2.5796669394621774]
  joint2: [-6.253614568521552, -4.635014040695569]
control: {basis: legendre, degree: 5}
bounds:
- {joint: joint2, quantity: torque, lower: -0.5705148519754456, upper: 0.2945121658543778}
solver: {tolerance: 1.0e-06}
