# corpus task 055-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 5.736)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.012}
horizon: 3.36
start:
  joint1: [-0.043, 0.0]
  joint2: [-0.0333, 0.0]
goal:
  joint1: [-3.7912368878112237, -0.11338052229880699]
  joint2: [8.59559549250099, 4.515874809475629]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: velocity, lower: -18.449401148801233, upper: 18.449401148801233}
solver: {tolerance: 1.0e-06}
