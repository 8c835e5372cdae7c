# corpus task 038-rrr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['velocity', 'urdf_limit'], 0 obstacles, far (passive excursion 1.413)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.062, wrist: 0.286}
horizon: 2.67
start:
  shoulder: [-0.7142, 0.0]
  elbow: [0.558, 0.0]
  wrist: [-0.2153, 0.0]
goal:
  frame: link3
  position: [1.161650555856618, -0.10129875738193962, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -14.872261685578707, upper: 14.872261685578707}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
