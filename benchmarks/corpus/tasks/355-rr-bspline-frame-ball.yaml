# corpus task 355-rr-bspline-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit', 'position', 'clearance'], 1 obstacles, far (passive excursion 0.798)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 2.08
start:
  shoulder: [0.668, 0.0]
  elbow: [-1.4694, 0.0]
goal:
  frame: tip
  position: [0.9272434313901416, -0.17803046844822193, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: position, lower: 0.02329173691164889, upper: 0.7907178443762286}
- distance: [all, ball]
  lower: 0.1875
obstacles:
- name: ball
  shape: sphere
  radius: 0.066
  position: [0.20083140802740534, 0.6124057367045221, 0.0]
solver: {tolerance: 1.0e-06}
