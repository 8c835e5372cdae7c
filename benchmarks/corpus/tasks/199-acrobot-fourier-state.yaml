# corpus task 199-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 5.886)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.001}
horizon: 2.05
start:
  joint1: [0.075, 0.0]
  joint2: [-0.1771, 0.0]
goal:
  joint1: [-3.6614509891032836, 12.879083626122508]
  joint2: [-0.2993094821710649, 0.2650566043750738]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint2, quantity: acceleration, lower: -0.6506763450309737, upper: 1.680239941405514}
- {joint: joint2, quantity: torque, lower: -0.3509613902323698, upper: 0.10099369091748708}
solver: {tolerance: 1.0e-05}
