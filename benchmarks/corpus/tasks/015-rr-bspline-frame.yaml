# corpus task 015-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.153)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.115}
horizon: 1.11
start:
  shoulder: [-0.7926, 0.0]
  elbow: [-0.2107, 0.0]
goal:
  frame: tip
  position: [0.4393121689933236, -0.7969504865545367, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
