# corpus task 252-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds none, 0 obstacles, swing-up (passive excursion 2.112)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.48
start:
  shoulder: [-0.4951, 0.0]
  elbow: [-0.6882, 0.0]
  wrist: [0.5071, 0.0]
goal:
  frame: link3
  position: [-0.7661016861935603, -0.23382351867533507, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 6}
solver: {tolerance: 1.0e-06}
