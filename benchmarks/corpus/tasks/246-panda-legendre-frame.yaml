# corpus task 246-panda-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['position'], 0 obstacles, far (passive excursion 0.652)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.068}
horizon: 2.85
start:
  panda_joint1: [-1.7252, 0.0]
  panda_joint2: [-0.9668, 0.0]
  panda_joint3: [-1.7302, 0.0]
  panda_joint4: [-2.0672, 0.0]
  panda_joint5: [-1.1352, 0.0]
  panda_joint6: [1.2752, 0.0]
  panda_joint7: [-0.0695, 0.0]
  panda_finger_joint1: [0.0236, 0.0]
  panda_finger_joint2: [0.0146, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.554684926924666, -0.4278429082396281, 0.6311565558334465]
  axes: [x, y, z]
control: {basis: legendre, degree: 7}
bounds:
- {joint: panda_joint3, quantity: position, lower: -5.343129510021058, upper: -1.1083847864065892}
solver: {tolerance: 0.0001}
