# corpus task 184-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position'], 0 obstacles, swing-up (passive excursion 4.223)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.062}
horizon: 2.71
start:
  joint1: [0.0552, 0.0]
  joint2: [-0.0734, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.14123319250830155, -0.12327059229540664]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint2, quantity: position, lower: -4.7905497415245035, upper: 0.13017942898861934}
solver: {tolerance: 1.0e-06}
