# corpus task 228-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'acceleration'], 0 obstacles, swing-up (passive excursion 3.539)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.074}
horizon: 1.64
start:
  joint1: [0.1194, 0.0]
  joint2: [0.124, 0.0]
goal:
  joint1: [3.367730868722641, -2.3987806272942485]
  joint2: [16.527709631992185, 18.938303068036646]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: velocity, lower: -22.092396935989868, upper: 22.092396935989868}
- {joint: joint2, quantity: acceleration, lower: -2.0749677744542314, upper: 21.260440656838988}
solver: {tolerance: 1.0e-06}
