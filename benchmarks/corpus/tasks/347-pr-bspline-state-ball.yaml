# corpus task 347-pr-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['position', 'velocity', 'clearance'], 1 obstacles, far (passive excursion 0.629)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.14
start:
  cart: [-0.0955, 0.0]
  pendulum: [-1.4644, 0.0]
goal:
  cart: [-1.039218689205374, -2.290375641113701]
  pendulum: [-1.6759395084862398, -4.2317842103714955]
control: {basis: bspline, knots: 5}
bounds:
- {joint: cart, quantity: position, lower: -1.1417698227520565, upper: 0.06582502180302627}
- {joint: all, quantity: velocity, lower: -5.981585861368249, upper: 5.981585861368249}
- distance: [all, ball]
  lower: 0.1213
obstacles:
- name: ball
  shape: sphere
  radius: 0.041
  position: [0.41045175702812053, 0.0, -0.19963166468589416]
solver: {tolerance: 1.0e-06}
