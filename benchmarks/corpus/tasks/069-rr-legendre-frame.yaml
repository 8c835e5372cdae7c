# corpus task 069-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.897)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.1
start:
  shoulder: [0.782, 0.0]
  elbow: [-0.4059, 0.0]
goal:
  frame: tip
  position: [0.3121670518285208, -0.13941247057085815, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
