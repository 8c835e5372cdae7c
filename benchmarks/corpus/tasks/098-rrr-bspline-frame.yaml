# corpus task 098-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.393)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 1.91
start:
  shoulder: [0.3554, 0.0]
  elbow: [-0.5108, 0.0]
  wrist: [-1.0514, 0.0]
goal:
  frame: link3
  position: [0.5998799828206454, -0.07184033132082099, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
