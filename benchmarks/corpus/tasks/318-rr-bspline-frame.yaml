# corpus task 318-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.057)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.265}
horizon: 2.31
start:
  shoulder: [0.9217, 0.0]
  elbow: [0.2722, 0.0]
goal:
  frame: tip
  position: [0.5774448938874216, 0.8159190539397692, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
