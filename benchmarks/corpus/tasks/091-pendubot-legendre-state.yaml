# corpus task 091-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 7.189)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.059}
horizon: 3.17
start:
  joint1: [0.2907, 0.0]
  joint2: [-0.2555, 0.0]
goal:
  joint1: [10.588869261743518, -1.2559202389846342]
  joint2: [-7.444755582142014, 0.0366290297776585]
control: {basis: legendre, degree: 6}
bounds:
- {joint: joint1, quantity: position, lower: -0.04368673106945953, upper: 11.0709410868818}
- {joint: joint1, quantity: torque, lower: -0.8687320186430489, upper: 1.2864493086247708}
solver: {tolerance: 1.0e-06}
