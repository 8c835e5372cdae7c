# corpus task 109-acrobot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque', 'position'], 0 obstacles, swing-up (passive excursion 2.828)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.085}
horizon: 2.55
start:
  joint1: [-0.2055, 0.0]
  joint2: [0.2722, 0.0]
goal:
  joint1: [-2.440724782164344, 0.3517914984568258]
  joint2: [3.704583581251924, -1.709146434173227]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: joint2, quantity: torque, lower: -0.5381951601042453, upper: 0.16081762137830205}
- {joint: joint2, quantity: position, lower: 0.0060104137270844404, upper: 6.3926893362928805}
solver: {tolerance: 1.0e-06}
