# corpus task 281-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit', 'position', 'velocity'], 0 obstacles, near (passive excursion 0.268)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 1.74
start:
  shoulder: [0.1015, 0.0]
  elbow: [0.9985, 0.0]
  wrist: [0.1277, 0.0]
goal:
  shoulder: [-0.2197519104626685, -0.05268866310248582]
  elbow: [1.226397368213893, -0.1685026806281572]
  wrist: [0.6374697515871196, 0.6818745266097425]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: elbow, quantity: position, lower: 0.9504881745562966, upper: 1.3074198488269149}
- {joint: all, quantity: velocity, lower: -0.762689537704499, upper: 0.762689537704499}
solver: {tolerance: 1.0e-06}
