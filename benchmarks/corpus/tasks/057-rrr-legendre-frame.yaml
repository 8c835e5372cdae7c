# corpus task 057-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['torque', 'position', 'urdf_limit'], 0 obstacles, near (passive excursion 0.191)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.067}
horizon: 2.42
start:
  shoulder: [0.8991, 0.0]
  elbow: [-0.3658, 0.0]
  wrist: [-0.5865, 0.0]
goal:
  frame: link3
  position: [1.0873481836115102, 0.42010992483776144, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 3}
bounds:
- {joint: elbow, quantity: torque, lower: -0.20959081684648773, upper: 0.1381179840463582}
- {joint: wrist, quantity: position, lower: -0.7180668074089747, upper: -0.35258003151258516}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
