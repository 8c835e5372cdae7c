# corpus task 265-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['position', 'torque', 'acceleration'], 0 obstacles, far (passive excursion 1.33)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.114, wrist: 0.099}
horizon: 2.32
start:
  shoulder: [0.2652, 0.0]
  elbow: [-0.1418, 0.0]
  wrist: [0.2643, 0.0]
goal:
  frame: link3
  position: [0.5000637158548351, -0.785230779605416, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 6}
bounds:
- {joint: elbow, quantity: position, lower: -0.22182408292296488, upper: 1.2680142680317825}
- {joint: shoulder, quantity: torque, lower: -1.3112210772430375, upper: -0.012988721253455238}
- {joint: shoulder, quantity: acceleration, lower: -2.3950483146004995, upper: -0.3421346243313307}
solver: {tolerance: 1.0e-05}
