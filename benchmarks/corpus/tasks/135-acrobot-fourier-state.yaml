# corpus task 135-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 4.356)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.031}
horizon: 1.89
start:
  joint1: [0.1755, 0.0]
  joint2: [0.201, 0.0]
goal:
  joint1: [3.4882666571444894, -3.461819757145779]
  joint2: [-0.5368926196085302, 3.7388715222797777]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: joint2, quantity: torque, lower: -0.36032559361081024, upper: 0.15389504461546505}
solver: {tolerance: 1.0e-05}
