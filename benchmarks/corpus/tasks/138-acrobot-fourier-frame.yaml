# corpus task 138-acrobot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position', 'velocity'], 0 obstacles, swing-up (passive excursion 3.41)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.093}
horizon: 3.56
start:
  joint1: [0.0335, 0.0]
  joint2: [0.0133, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.20651363947973625, -0.033470635478230815]
  axes: [y]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint2, quantity: position, lower: -0.3877829013443446, upper: 5.0468253350157095}
- {joint: all, quantity: velocity, lower: -7.859321155927479, upper: 7.859321155927479}
solver: {tolerance: 0.0001}
