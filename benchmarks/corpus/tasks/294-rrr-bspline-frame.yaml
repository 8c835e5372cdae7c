# corpus task 294-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds none, 0 obstacles, far (passive excursion 0.757)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.237}
horizon: 2.77
start:
  shoulder: [-0.2002, 0.0]
  elbow: [-0.3164, 0.0]
  wrist: [0.3627, 0.0]
goal:
  frame: link3
  position: [-0.1029235658722297, -1.182451257097246, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 5}
solver: {tolerance: 0.0001}
