# corpus task 215-panda-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint2', 'panda_joint6'], bounds ['position'], 0 obstacles, swing-up (passive excursion 4.619)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint2, panda_joint6]
horizon: 1.52
start:
  panda_joint1: [1.3239, 0.0]
  panda_joint2: [0.0112, 0.0]
  panda_joint3: [0.5785, 0.0]
  panda_joint4: [-1.6736, 0.0]
  panda_joint5: [-1.647, 0.0]
  panda_joint6: [1.6695, 0.0]
  panda_joint7: [-0.9123, 0.0]
  panda_finger_joint1: [0.0169, 0.0]
  panda_finger_joint2: [0.0134, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.44246404023631863, -0.5187426190784186, -0.26532544560540866]
  axes: [x, y, z]
control: {basis: legendre, degree: 6}
bounds:
- {joint: panda_joint1, quantity: position, lower: 1.2762295379349526, upper: 1.8178003483413514}
solver: {tolerance: 1.0e-06}
