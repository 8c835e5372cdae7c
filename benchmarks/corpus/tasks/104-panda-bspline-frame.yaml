# corpus task 104-panda-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['urdf_limit', 'acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 4.55)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.103}
horizon: 2.61
start:
  panda_joint1: [0.717, 0.0]
  panda_joint2: [-0.5703, 0.0]
  panda_joint3: [-0.7193, 0.0]
  panda_joint4: [-1.4977, 0.0]
  panda_joint5: [0.9457, 0.0]
  panda_joint6: [2.1787, 0.0]
  panda_joint7: [-1.0552, 0.0]
  panda_finger_joint1: [0.0282, 0.0]
  panda_finger_joint2: [0.0188, 0.0]
goal:
  frame: panda_hand_tcp
  position: [-0.5787729301465669, -0.20243005696868696, 0.4870349959955499]
  axes: [x, y, z]
control: {basis: bspline, knots: 6}
bounds:
- {joint: panda_joint1, quantity: position, urdf_limit: true}
- {joint: panda_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: position, urdf_limit: true}
- {joint: panda_joint6, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint1, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: acceleration, lower: -0.5106675140750897, upper: 0.2142330908745173}
- {joint: panda_joint3, quantity: torque, lower: -10.25000135281585, upper: 16.226232836158076}
solver: {tolerance: 0.0001}
