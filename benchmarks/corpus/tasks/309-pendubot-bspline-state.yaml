# corpus task 309-pendubot-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 2.471)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.083}
horizon: 3.14
start:
  joint1: [-0.2891, 0.0]
  joint2: [0.2463, 0.0]
goal:
  joint1: [-2.057032365879464, -0.8407990413259574]
  joint2: [-1.2762515829858574, 0.7892790466867544]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -3.9894664159048063, upper: 3.9894664159048063}
solver: {tolerance: 0.0001}
