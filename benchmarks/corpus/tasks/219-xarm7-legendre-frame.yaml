# corpus task 219-xarm7-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.285)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.77
start:
  joint1: [0.6004, 0.0]
  joint2: [-0.9425, 0.0]
  joint3: [-0.4038, 0.0]
  joint4: [1.6943, 0.0]
  joint5: [0.4679, 0.0]
  joint6: [-0.5714, 0.0]
  joint7: [-0.8332, 0.0]
goal:
  frame: link_eef
  position: [-0.07607466943775971, -0.059692419695497226, -0.42948276522610734]
  axes: [x, y, z]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint4, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, urdf_limit: true}
- {joint: joint6, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
