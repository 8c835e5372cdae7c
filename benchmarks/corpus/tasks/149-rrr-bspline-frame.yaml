# corpus task 149-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.163)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.017}
horizon: 2.88
start:
  shoulder: [-0.5944, 0.0]
  elbow: [0.6419, 0.0]
  wrist: [1.0877, 0.0]
goal:
  frame: link3
  position: [-0.8512918434205354, -0.03217777944457656, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
