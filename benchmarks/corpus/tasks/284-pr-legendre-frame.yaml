# corpus task 284-pr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.395)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 2.26
start:
  cart: [0.0998, 0.0]
  pendulum: [-1.6447, 0.0]
goal:
  frame: tip
  position: [5.696313062357742, 0.0, -0.18988872791548167]
  axes: [x, z]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
