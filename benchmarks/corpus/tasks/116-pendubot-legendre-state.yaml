# corpus task 116-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 5.105)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.005}
horizon: 2.5
start:
  joint1: [-0.0724, 0.0]
  joint2: [-0.2797, 0.0]
goal:
  joint1: [-8.039970996645524, -7.3451393305404515]
  joint2: [4.82489258983135, 16.94098883235075]
control: {basis: legendre, degree: 4}
bounds:
- {joint: all, quantity: velocity, lower: -18.068170595478733, upper: 18.068170595478733}
solver: {tolerance: 0.0001}
