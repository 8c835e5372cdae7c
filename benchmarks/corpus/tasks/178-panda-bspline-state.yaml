# corpus task 178-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['velocity', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 4.297)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.278}
horizon: 1.76
start:
  panda_joint1: [-1.5134, 0.0]
  panda_joint2: [0.5068, 0.0]
  panda_joint3: [1.318, 0.0]
  panda_joint4: [-0.966, 0.0]
  panda_joint5: [-0.2816, 0.0]
  panda_joint6: [2.952, 0.0]
  panda_joint7: [1.486, 0.0]
  panda_finger_joint1: [0.013, 0.0]
  panda_finger_joint2: [0.0229, 0.0]
goal:
  panda_joint1: [-1.300967281192868, 0.17109301712988112]
  panda_joint2: [0.43309573515902927, -0.21568977733896375]
  panda_joint3: [1.3712304858919167, -0.010961654935142291]
  panda_joint4: [-1.826985239708906, 2.271439976570991]
  panda_joint5: [-0.5240583966269153, -0.20339562208939838]
  panda_joint6: [2.709458779947923, -0.30307611239174465]
  panda_joint7: [1.2486746622830305, -0.10185763912892369]
  panda_finger_joint1: [0.013597678158876412, 0.0019570867510613384]
  panda_finger_joint2: [0.02469769072248455, 0.0009663254813176682]
control: {basis: bspline, knots: 5}
bounds:
- {joint: all, quantity: velocity, lower: -8.28607882463118, upper: 8.28607882463118}
- {joint: panda_joint1, quantity: position, urdf_limit: true}
- {joint: panda_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: position, urdf_limit: true}
- {joint: panda_joint6, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint1, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
