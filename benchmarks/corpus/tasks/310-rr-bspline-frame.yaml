# corpus task 310-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity', 'position'], 0 obstacles, near (passive excursion 0.368)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.181}
horizon: 1.73
start:
  shoulder: [0.2502, 0.0]
  elbow: [-1.3071, 0.0]
goal:
  frame: tip
  position: [0.4675566271626702, -0.7593202547429758, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: velocity, lower: -0.8772622901921626, upper: 0.8772622901921626}
- {joint: shoulder, quantity: position, lower: -0.6564552229535678, upper: 0.362494175770603}
solver: {tolerance: 1.0e-06}
