# corpus task 276-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit', 'position'], 0 obstacles, near (passive excursion 0.175)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.238}
horizon: 1.89
start:
  shoulder: [-0.4121, 0.0]
  elbow: [0.3662, 0.0]
goal:
  frame: tip
  position: [0.10383012290635901, 0.13636619268486175, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: position, lower: -0.5924041175755252, upper: -0.40657185380463023}
solver: {tolerance: 0.0001}
