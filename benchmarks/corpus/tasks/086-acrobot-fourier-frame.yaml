# corpus task 086-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 3.328)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.082}
horizon: 1.98
start:
  joint1: [-0.1276, 0.0]
  joint2: [-0.0251, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.13270008542121797, -0.07210847671160495]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint2, quantity: torque, lower: -0.4559956290240363, upper: 0.20390756124530507}
- {joint: joint2, quantity: acceleration, lower: -2.8161420671186677, upper: 0.45131290461831886}
solver: {tolerance: 0.0001}
