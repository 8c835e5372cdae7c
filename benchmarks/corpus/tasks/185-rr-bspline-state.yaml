# corpus task 185-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['acceleration', 'velocity'], 0 obstacles, near (passive excursion 0.023)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 1.73
start:
  shoulder: [0.685, 0.0]
  elbow: [1.4205, 0.0]
goal:
  shoulder: [0.6753299353024088, -0.07293226447587811]
  elbow: [1.472459186786339, 0.4001460351608799]
control: {basis: bspline, knots: 6}
bounds:
- {joint: elbow, quantity: acceleration, lower: -4.87840024435597, upper: 1.6802538715914626}
- {joint: all, quantity: velocity, lower: -0.4434979012710522, upper: 0.4434979012710522}
solver: {tolerance: 0.0001}
