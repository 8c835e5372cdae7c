# corpus task 031-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['position', 'urdf_limit', 'velocity'], 0 obstacles, far (passive excursion 1.767)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.151}
horizon: 2.64
start:
  shoulder: [0.1202, 0.0]
  elbow: [0.5349, 0.0]
  wrist: [-0.8785, 0.0]
goal:
  frame: link3
  position: [-0.08049698561321367, -0.9698117575203458, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 7}
bounds:
- {joint: elbow, quantity: position, lower: -1.7928687126687382, upper: 0.826349405779413}
- {joint: all, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -20.369304797249722, upper: 20.369304797249722}
solver: {tolerance: 1.0e-05}
