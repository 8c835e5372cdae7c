# corpus task 002-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration', 'velocity'], 0 obstacles, swing-up (passive excursion 4.458)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.081}
horizon: 2.08
start:
  joint1: [-0.2191, 0.0]
  joint2: [0.0693, 0.0]
goal:
  joint1: [1.5412650731466815, 0.8713656505394113]
  joint2: [-4.388635977249427, -1.1799250416706]
control: {basis: legendre, degree: 6}
bounds:
- {joint: joint1, quantity: acceleration, lower: -2.7533275750864092, upper: 1.634660971605318}
- {joint: all, quantity: velocity, lower: -4.1148924552140675, upper: 4.1148924552140675}
solver: {tolerance: 1.0e-06}
