# corpus task 111-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds none, 0 obstacles, swing-up (passive excursion 4.14)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.054}
horizon: 3.67
start:
  joint1: [-0.1451, 0.0]
  joint2: [0.1983, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.12056806909634799, -0.18749684783467924]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 2}
solver: {tolerance: 1.0e-06}
