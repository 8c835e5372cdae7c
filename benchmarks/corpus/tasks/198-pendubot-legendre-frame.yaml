# corpus task 198-pendubot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 4.209)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.01}
horizon: 3.24
start:
  joint1: [0.1441, 0.0]
  joint2: [0.0636, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.10533976729442432, -0.14903485576285308]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint1, quantity: torque, lower: -0.7669321838259402, upper: 0.24929128650106452}
- {joint: joint1, quantity: acceleration, lower: -0.8618113075807958, upper: 0.36252834273582046}
solver: {tolerance: 1.0e-06}
