# corpus task 115-xarm7-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['position'], 0 obstacles, far (passive excursion 1.978)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 2.36
start:
  joint1: [0.4558, 0.0]
  joint2: [-0.4874, 0.0]
  joint3: [0.8923, 0.0]
  joint4: [1.2135, 0.0]
  joint5: [0.7095, 0.0]
  joint6: [1.5593, 0.0]
  joint7: [0.8837, 0.0]
goal:
  frame: link_eef
  position: [0.49732839274609586, 0.026377728393886968, -0.11814884700744802]
  axes: [x, y, z]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint5, quantity: position, lower: -2.380824121628365, upper: 0.7909646413221024}
solver: {tolerance: 0.0001}
