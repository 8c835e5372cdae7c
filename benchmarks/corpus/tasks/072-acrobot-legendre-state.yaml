# corpus task 072-acrobot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint1'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 4.214)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.97
start:
  joint1: [0.0495, 0.0]
  joint2: [0.2459, 0.0]
goal:
  joint1: [3.9070529294938883, 0.8535435484369136]
  joint2: [-15.52924771004542, -7.379841713879172]
control: {basis: legendre, degree: 6}
bounds:
- {joint: joint2, quantity: torque, lower: -0.8061910910411452, upper: 0.19964135890147278}
solver: {tolerance: 0.0001}
