# corpus task 036-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['velocity', 'torque'], 0 obstacles, swing-up (passive excursion 6.153)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.006}
horizon: 2.58
start:
  joint1: [0.2543, 0.0]
  joint2: [-0.0798, 0.0]
goal:
  joint1: [2.7900137095632407, 5.820324362613039]
  joint2: [-12.221654046919811, -9.072273253775105]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: velocity, lower: -27.170710411781883, upper: 27.170710411781883}
- {joint: joint2, quantity: torque, lower: -1.4859720504458127, upper: 0.6714217023971466}
solver: {tolerance: 0.0001}
