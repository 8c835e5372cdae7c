# corpus task 061-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 4.093)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.033}
horizon: 3.35
start:
  joint1: [0.1843, 0.0]
  joint2: [0.1989, 0.0]
goal:
  joint1: [2.1938231676423605, 0.7174082577865685]
  joint2: [-4.35615912708949, -1.15695823928457]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: all, quantity: velocity, lower: -12.17739155324916, upper: 12.17739155324916}
solver: {tolerance: 1.0e-05}
