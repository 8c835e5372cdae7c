# corpus task 292-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds none, 0 obstacles, far (passive excursion 1.153)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.215}
horizon: 1.5
start:
  shoulder: [0.2392, 0.0]
  elbow: [0.3325, 0.0]
  wrist: [0.7668, 0.0]
goal:
  frame: link3
  position: [-0.1825676414748949, -0.7447250183659404, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 3}
solver: {tolerance: 0.0001}
