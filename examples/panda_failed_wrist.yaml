# example-robot-data's Panda with its last wrist motor failed (panda_joint7 passive), its hand's
# point reaching a place 0.1 m away, every joint inside its URDF position limits: the fingers'
# range (0 to 0.04 m) is narrower than the penalty's margin at beta = 100 (about 0.1; with
# `solver: {beta: 100}` the plan does not converge in 1000 iterations), so uaplan chooses beta from
# it: 785, a margin of 0.01 (the summary says so).
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 2.0
start:
  panda_joint1: [0, 0]
  panda_joint2: [-0.785, 0]
  panda_joint3: [0, 0]
  panda_joint4: [-2.356, 0]
  panda_joint5: [0, 0]
  panda_joint6: [1.571, 0]
  panda_joint7: [0.785, 0]
  panda_finger_joint1: [0.02, 0]
  panda_finger_joint2: [0.02, 0]
goal:
  frame: panda_hand_tcp
  position: [0.35, 0.1, 0.45]
bounds:
  - {joint: all, quantity: position, urdf_limit: true}
control:
  harmonics: 3
