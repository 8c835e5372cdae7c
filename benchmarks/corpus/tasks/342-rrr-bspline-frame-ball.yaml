# corpus task 342-rrr-bspline-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'clearance'], 1 obstacles, far (passive excursion 0.997)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.1}
horizon: 1.94
start:
  shoulder: [-0.2238, 0.0]
  elbow: [-1.1783, 0.0]
  wrist: [-0.3353, 0.0]
goal:
  frame: link3
  position: [0.13499490231569317, -0.8737884724759439, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 5}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -13.073498491200692, upper: 1.9300934062915087}
- distance: [all, ball]
  lower: 0.0654
obstacles:
- name: ball
  shape: sphere
  radius: 0.041
  position: [0.22717026583375194, 0.10437274702249855, 0.0]
solver: {tolerance: 1.0e-06}
