# corpus task 152-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.321)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.203}
horizon: 1.69
start:
  shoulder: [0.9937, 0.0]
  elbow: [0.8649, 0.0]
goal:
  frame: tip
  position: [0.8071267770207025, -0.3503924682106154, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
