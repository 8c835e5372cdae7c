# corpus task 358-pr-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'acceleration', 'position', 'clearance'], 1 obstacles, near (passive excursion 0.164)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 2.35
start:
  cart: [-0.233, 0.0]
  pendulum: [-1.4937, 0.0]
goal:
  cart: [-0.1935019996624584, 0.15188994113061918]
  pendulum: [-1.6092375574633506, -0.20296058081144425]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -0.4962972248867634, upper: 0.4962972248867634}
- {joint: cart, quantity: acceleration, lower: -0.9689100460560416, upper: 0.4291656419385796}
- {joint: cart, quantity: position, lower: -0.288192796821243, upper: -0.1890523646737016}
- distance: [all, ball]
  lower: 0.0578
obstacles:
- name: ball
  shape: sphere
  radius: 0.069
  position: [0.02443653237378946, 0.0, -0.09992183857501435]
solver: {tolerance: 1.0e-06}
