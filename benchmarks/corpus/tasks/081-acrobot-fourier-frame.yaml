# corpus task 081-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 3.882)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.048}
horizon: 2.72
start:
  joint1: [-0.0682, 0.0]
  joint2: [-0.104, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.1274660839814969, -0.04374433035708995]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint2, quantity: torque, lower: -0.6579849134546916, upper: 0.5076905588030131}
solver: {tolerance: 1.0e-05}
