# corpus task 245-pr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['position', 'velocity'], 0 obstacles, near (passive excursion 0.057)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.087}
horizon: 2.25
start:
  cart: [-0.0021, 0.0]
  pendulum: [-1.5177, 0.0]
goal:
  cart: [0.14024047145462004, -0.01366910482381709]
  pendulum: [-1.5579116867564002, 0.01833097236947905]
control: {basis: bspline, knots: 6}
bounds:
- {joint: cart, quantity: position, lower: -0.04350951223977211, upper: 0.18212588825274267}
- {joint: all, quantity: velocity, lower: -0.1866675243801264, upper: 0.1866675243801264}
solver: {tolerance: 1.0e-06}
