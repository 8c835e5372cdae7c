# corpus task 325-pr-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'clearance'], 1 obstacles, near (passive excursion 0.267)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.211}
horizon: 2.45
start:
  cart: [-0.07, 0.0]
  pendulum: [-1.3138, 0.0]
goal:
  cart: [2.0368348461670696, 1.290404240899883]
  pendulum: [-1.5808222910612948, 0.008145175028234614]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -1.3354945521917934, upper: 1.3354945521917934}
- distance: [all, ball]
  lower: 0.1825
obstacles:
- name: ball
  shape: sphere
  radius: 0.035
  position: [2.4754731775707413, 0.0, -0.19965591838843763]
solver: {tolerance: 1.0e-06}
