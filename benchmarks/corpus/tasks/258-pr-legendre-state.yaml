# corpus task 258-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.227)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.11}
horizon: 1.56
start:
  cart: [-0.2113, 0.0]
  pendulum: [-1.8684, 0.0]
goal:
  cart: [0.19932595739418005, 0.6903671660577192]
  pendulum: [-1.6416501748359722, 0.10420655410673337]
control: {basis: legendre, degree: 7}
solver: {tolerance: 1.0e-06}
