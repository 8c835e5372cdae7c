# corpus task 119-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity'], 0 obstacles, near (passive excursion 0.155)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 1.46
start:
  shoulder: [0.884, 0.0]
  elbow: [0.2498, 0.0]
goal:
  frame: tip
  position: [0.626623334420655, 0.7637860521309348, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -0.7098346166321599, upper: 0.7098346166321599}
solver: {tolerance: 0.0001}
