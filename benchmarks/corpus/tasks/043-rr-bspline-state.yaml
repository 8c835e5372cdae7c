# corpus task 043-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque', 'urdf_limit', 'position'], 0 obstacles, near (passive excursion 0.116)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.12}
horizon: 1.77
start:
  shoulder: [-0.1433, 0.0]
  elbow: [-1.1295, 0.0]
goal:
  shoulder: [0.2704773186138517, 0.20939100320408457]
  elbow: [-1.2140234795950322, 0.03608384658788994]
control: {basis: bspline, knots: 7}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.2238209170601854, upper: 0.748872036080562}
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: position, lower: -0.1701051513283133, upper: 0.297282469942165}
solver: {tolerance: 1.0e-06}
