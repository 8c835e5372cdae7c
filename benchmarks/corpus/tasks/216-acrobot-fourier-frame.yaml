# corpus task 216-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'torque'], 0 obstacles, swing-up (passive excursion 4.608)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.021}
horizon: 3.5
start:
  joint1: [0.2193, 0.0]
  joint2: [-0.2259, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.030085587561959483, -0.2610193374430484]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: velocity, lower: -13.80060431689633, upper: 13.80060431689633}
- {joint: joint2, quantity: torque, lower: -0.36596088929450604, upper: 0.12539507734696081}
solver: {tolerance: 0.0001}
