# corpus task 049-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.352)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.007}
horizon: 1.76
start:
  panda_joint1: [0.1875, 0.0]
  panda_joint2: [0.1462, 0.0]
  panda_joint3: [0.0946, 0.0]
  panda_joint4: [-1.1408, 0.0]
  panda_joint5: [-1.2241, 0.0]
  panda_joint6: [2.0428, 0.0]
  panda_joint7: [1.546, 0.0]
  panda_finger_joint1: [0.0221, 0.0]
  panda_finger_joint2: [0.0255, 0.0]
goal:
  panda_joint1: [2.793154036259928, 2.609623603477421]
  panda_joint2: [0.7502085062935471, 0.6537702069907113]
  panda_joint3: [-0.6411181486497752, -0.9394616500470638]
  panda_joint4: [-2.0493882717334313, -1.3132571596764613]
  panda_joint5: [0.2281022795995041, 2.138911414178135]
  panda_joint6: [5.430288256270887, 3.7842914359697133]
  panda_joint7: [3.8976756360275027, 1.771590990441621]
  panda_finger_joint1: [0.03050862963037569, 0.01378307113826887]
  panda_finger_joint2: [0.058319633160405476, 0.03129304026671039]
control: {basis: legendre, degree: 6}
bounds:
- {joint: panda_finger_joint2, quantity: torque, lower: -0.09115615320161216, upper: 0.2027196797963639}
solver: {tolerance: 0.0001}
