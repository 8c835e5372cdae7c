# corpus task 147-xarm7-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['torque', 'position', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 2.369)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.87
start:
  joint1: [-0.2549, 0.0]
  joint2: [-1.1494, 0.0]
  joint3: [-0.431, 0.0]
  joint4: [0.6945, 0.0]
  joint5: [-0.4237, 0.0]
  joint6: [-0.1136, 0.0]
  joint7: [0.7674, 0.0]
goal:
  frame: link_eef
  position: [-0.3221436319285681, 0.12067876629087669, 0.10707696462842331]
  axes: [x, y, z]
control: {basis: bspline, knots: 4}
bounds:
- {joint: joint3, quantity: torque, lower: -1.1154564709368806, upper: 6.235938907243149}
- {joint: joint1, quantity: position, lower: -0.5706850124611532, upper: -0.23496687516397427}
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint4, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, urdf_limit: true}
- {joint: joint6, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
