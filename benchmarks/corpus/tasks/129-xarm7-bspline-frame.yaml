# corpus task 129-xarm7-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.557)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.75
start:
  joint1: [0.1556, 0.0]
  joint2: [-1.0075, 0.0]
  joint3: [-0.5029, 0.0]
  joint4: [1.5291, 0.0]
  joint5: [-0.8979, 0.0]
  joint6: [0.7554, 0.0]
  joint7: [-0.5132, 0.0]
goal:
  frame: link_eef
  position: [0.05901280507341529, 0.2517341591283858, 0.20050345333647948]
  axes: [x, y, z]
control: {basis: bspline, knots: 8}
bounds:
- {joint: joint6, quantity: torque, lower: -1.3068089145928876, upper: -0.05627271962530944}
solver: {tolerance: 0.0001}
