# corpus task 192-xarm7-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds none, 0 obstacles, swing-up (passive excursion 3.246)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 2.92
start:
  joint1: [0.9386, 0.0]
  joint2: [0.0934, 0.0]
  joint3: [-0.3757, 0.0]
  joint4: [2.2768, 0.0]
  joint5: [-0.3426, 0.0]
  joint6: [-0.1792, 0.0]
  joint7: [0.3848, 0.0]
goal:
  frame: link_eef
  position: [0.11425495231858396, -0.08864768256132756, 0.41905082964949314]
  axes: [x, y, z]
control: {basis: legendre, degree: 6}
solver: {tolerance: 1.0e-05}
