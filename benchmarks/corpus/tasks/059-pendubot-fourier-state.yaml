# corpus task 059-pendubot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque', 'velocity', 'position'], 0 obstacles, swing-up (passive excursion 3.648)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.035}
horizon: 3.7
start:
  joint1: [-0.0338, 0.0]
  joint2: [-0.1682, 0.0]
goal:
  joint1: [-7.057626309184591, -3.7791308221674766]
  joint2: [3.480196445254098, 3.9105083631385056]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint1, quantity: torque, lower: -0.9133371074476979, upper: 0.7340103973479319}
- {joint: all, quantity: velocity, lower: -9.283286257698704, upper: 9.283286257698704}
- {joint: joint1, quantity: position, lower: -7.2067910823960455, upper: 0.11536477321145472}
solver: {tolerance: 1.0e-05}
