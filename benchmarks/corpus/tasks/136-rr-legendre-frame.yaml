# corpus task 136-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds none, 0 obstacles, far (passive excursion 0.814)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.125}
horizon: 2.54
start:
  shoulder: [-0.2733, 0.0]
  elbow: [-0.8747, 0.0]
goal:
  frame: tip
  position: [0.7014661748150135, -0.6163584673863551, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 6}
solver: {tolerance: 1.0e-06}
