# corpus task 022-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration'], 0 obstacles, far (passive excursion 1.136)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.177}
horizon: 2.51
start:
  shoulder: [-0.3021, 0.0]
  elbow: [0.4773, 0.0]
goal:
  frame: tip
  position: [0.911351448914768, -0.4114600073164464, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 7}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -1.2784345183590844, upper: 6.868232511696103}
solver: {tolerance: 1.0e-05}
