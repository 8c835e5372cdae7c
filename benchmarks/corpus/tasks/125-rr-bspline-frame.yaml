# corpus task 125-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds none, 0 obstacles, near (passive excursion 0.36)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.178}
horizon: 2.5
start:
  shoulder: [-0.5145, 0.0]
  elbow: [-0.0307, 0.0]
goal:
  frame: tip
  position: [-0.11737467757716505, -0.979444810275234, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 8}
solver: {tolerance: 0.0001}
