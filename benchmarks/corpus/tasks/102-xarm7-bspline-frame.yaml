# corpus task 102-xarm7-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.817)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 2.99
start:
  joint1: [-0.5342, 0.0]
  joint2: [0.155, 0.0]
  joint3: [-0.1426, 0.0]
  joint4: [2.6407, 0.0]
  joint5: [0.3897, 0.0]
  joint6: [0.6817, 0.0]
  joint7: [0.4286, 0.0]
goal:
  frame: link_eef
  position: [0.045503306987996955, 0.22130781424065082, -0.45707005674502765]
  axes: [x, y, z]
control: {basis: bspline, knots: 8}
bounds:
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint4, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, urdf_limit: true}
- {joint: joint6, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
