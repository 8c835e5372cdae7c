# corpus task 040-pendubot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 2.078)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 1.92
start:
  joint1: [-0.0615, 0.0]
  joint2: [-0.1416, 0.0]
goal:
  joint1: [-4.826409544398075, -4.008695794145339]
  joint2: [1.0308827993645184, 3.249181088298628]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: joint2, quantity: position, lower: -2.7803478093049776, upper: 1.5916334722222478}
- {joint: joint1, quantity: torque, lower: -0.8457869822178792, upper: 0.6302500900902925}
solver: {tolerance: 1.0e-05}
