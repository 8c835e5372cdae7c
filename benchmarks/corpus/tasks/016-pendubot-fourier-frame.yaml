# corpus task 016-pendubot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration', 'velocity'], 0 obstacles, far (passive excursion 0.746)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.19
start:
  joint1: [0.2869, 0.0]
  joint2: [-0.1302, 0.0]
goal:
  frame: link2
  position: [0.0290872, 0.2587548847655527, -0.1143567759953999]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint1, quantity: acceleration, lower: -25.650238111380187, upper: 28.03812927465452}
- {joint: all, quantity: velocity, lower: -22.657273923526635, upper: 22.657273923526635}
solver: {tolerance: 0.0001}
