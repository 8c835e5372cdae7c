# corpus task 177-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds none, 0 obstacles, swing-up (passive excursion 3.669)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 2.06
start:
  joint1: [-0.1629, 0.0]
  joint2: [-0.1039, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.12391950071278025, -0.05590085865165646]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 2}
solver: {tolerance: 1.0e-06}
