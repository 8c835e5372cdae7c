# corpus task 338-pr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'velocity', 'clearance'], 1 obstacles, near (passive excursion 0.057)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.205}
horizon: 1.46
start:
  cart: [-0.1797, 0.0]
  pendulum: [-1.6101, 0.0]
goal:
  frame: tip
  position: [0.4095420582706418, 0.0, -0.1992200588632174]
  axes: [x, z]
control: {basis: legendre, degree: 5}
bounds:
- {joint: cart, quantity: torque, lower: -1.507292034457615, upper: 6.577201594356385}
- {joint: all, quantity: velocity, lower: -1.3050273521769464, upper: 1.3050273521769464}
- distance: [all, ball]
  lower: 0.1548
obstacles:
- name: ball
  shape: sphere
  radius: 0.08
  position: [0.8688395602721335, 0.0, -0.1992538010187025]
solver: {tolerance: 1.0e-06}
