# corpus task 254-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 2.196)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.198, wrist: 0.024}
horizon: 2.55
start:
  shoulder: [-0.923, 0.0]
  elbow: [-1.1127, 0.0]
  wrist: [-0.1669, 0.0]
goal:
  frame: link3
  position: [-0.7580989516093815, 0.9069646191453673, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 5}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -4.249581113753869, upper: -0.31036840702721885}
solver: {tolerance: 1.0e-06}
