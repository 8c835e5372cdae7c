# corpus task 316-pendubot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position'], 0 obstacles, swing-up (passive excursion 6.561)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.58
start:
  joint1: [-0.2005, 0.0]
  joint2: [-0.0125, 0.0]
goal:
  joint1: [10.311496138228984, 15.696424730059208]
  joint2: [-6.139902950932605, -1.5880362307641622]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint2, quantity: position, lower: -7.168811360055505, upper: 0.5827800166583159}
solver: {tolerance: 1.0e-05}
