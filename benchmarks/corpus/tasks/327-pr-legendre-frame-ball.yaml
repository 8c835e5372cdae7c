# corpus task 327-pr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['acceleration', 'clearance'], 1 obstacles, near (passive excursion 0.238)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.053}
horizon: 1.38
start:
  cart: [-0.0186, 0.0]
  pendulum: [-1.2856, 0.0]
goal:
  frame: tip
  position: [-2.1199566185733953, 0.0, -0.19977455997861543]
  axes: [x, z]
control: {basis: legendre, degree: 3}
bounds:
- {joint: cart, quantity: acceleration, lower: -6.239233387979937, upper: 2.3149632866255274}
- distance: [all, ball]
  lower: 0.1351
obstacles:
- name: ball
  shape: sphere
  radius: 0.059
  position: [0.46213769876411465, 0.0, -0.09949319231084125]
solver: {tolerance: 0.0001}
