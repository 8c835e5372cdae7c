# corpus task 164-pr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['acceleration'], 0 obstacles, far (passive excursion 0.812)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.103}
horizon: 2.15
start:
  cart: [0.1387, 0.0]
  pendulum: [-1.2763, 0.0]
goal:
  frame: tip
  position: [-13.43798384905736, 0.0, -0.10153671827375277]
  axes: [x, z]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: cart, quantity: acceleration, lower: -24.2904320612826, upper: 3.3443676952530934}
solver: {tolerance: 0.0001}
