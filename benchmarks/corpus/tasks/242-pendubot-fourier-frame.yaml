# corpus task 242-pendubot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position'], 0 obstacles, swing-up (passive excursion 6.981)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 2.71
start:
  joint1: [0.2425, 0.0]
  joint2: [-0.1376, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.250717637491502, -0.10998995301567807]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint1, quantity: position, lower: -5.164847609373604, upper: 1.4106982499305647}
solver: {tolerance: 1.0e-05}
