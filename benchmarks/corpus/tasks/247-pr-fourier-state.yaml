# corpus task 247-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'velocity', 'position'], 0 obstacles, far (passive excursion 0.607)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.142}
horizon: 2.18
start:
  cart: [0.2035, 0.0]
  pendulum: [-1.273, 0.0]
goal:
  cart: [8.195509273362322, 7.259491582458246]
  pendulum: [-1.874633314171137, -0.11408576153700303]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: cart, quantity: torque, lower: -2.3874150950134645, upper: 23.213871202816325}
- {joint: all, quantity: velocity, lower: -7.599541482661413, upper: 7.599541482661413}
- {joint: pendulum, quantity: position, lower: -1.9858268590386914, upper: -1.16674601653453}
solver: {tolerance: 1.0e-05}
