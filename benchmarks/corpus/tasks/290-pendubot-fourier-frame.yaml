# corpus task 290-pendubot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.362)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.079}
horizon: 2.05
start:
  joint1: [-0.1404, 0.0]
  joint2: [-0.1485, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.10050331776318863, -0.0671297120508908]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint1, quantity: torque, lower: -0.03293964986643454, upper: 0.46307121810834934}
solver: {tolerance: 1.0e-06}
