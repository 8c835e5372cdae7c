# corpus task 175-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['position', 'acceleration'], 0 obstacles, near (passive excursion 0.196)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
horizon: 1.9
start:
  shoulder: [-0.5382, 0.0]
  elbow: [-0.2627, 0.0]
  wrist: [-0.8327, 0.0]
goal:
  frame: link3
  position: [0.628474369180983, -0.966735482401369, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 4}
bounds:
- {joint: elbow, quantity: position, lower: -0.4002021562521144, upper: 0.20592177737899253}
- {joint: shoulder, quantity: acceleration, lower: -0.6812875377649654, upper: 0.8666667159849949}
solver: {tolerance: 0.0001}
