# corpus task 014-acrobot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['position'], 0 obstacles, swing-up (passive excursion 3.806)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.05}
horizon: 3.89
start:
  joint1: [0.2029, 0.0]
  joint2: [-0.2205, 0.0]
goal:
  joint1: [3.0926665153017376, -1.793637424126767]
  joint2: [6.4846258373306425, 3.0360278683949296]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint1, quantity: position, lower: -0.6027341756979112, upper: 4.814704967862414}
solver: {tolerance: 1.0e-06}
