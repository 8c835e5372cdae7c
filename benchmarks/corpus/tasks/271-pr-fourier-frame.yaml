# corpus task 271-pr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'velocity'], 0 obstacles, near (passive excursion 0.091)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.285}
horizon: 2.44
start:
  cart: [-0.0429, 0.0]
  pendulum: [-1.6207, 0.0]
goal:
  frame: tip
  position: [4.335433474593071, 0.0, -0.19877796336793352]
  axes: [x, z]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: cart, quantity: torque, lower: -5.692171189917563, upper: 10.855898981179458}
- {joint: all, quantity: velocity, lower: -3.6192780069859865, upper: 3.6192780069859865}
solver: {tolerance: 0.0001}
