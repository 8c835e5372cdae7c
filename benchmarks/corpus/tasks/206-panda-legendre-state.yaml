# corpus task 206-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['position', 'acceleration'], 0 obstacles, swing-up (passive excursion 4.126)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.07}
horizon: 2.82
start:
  panda_joint1: [-0.2308, 0.0]
  panda_joint2: [-0.2558, 0.0]
  panda_joint3: [1.5846, 0.0]
  panda_joint4: [-1.5555, 0.0]
  panda_joint5: [-1.0517, 0.0]
  panda_joint6: [2.8045, 0.0]
  panda_joint7: [0.8946, 0.0]
  panda_finger_joint1: [0.0235, 0.0]
  panda_finger_joint2: [0.0109, 0.0]
goal:
  panda_joint1: [-0.29839197865224965, -0.17826981301956665]
  panda_joint2: [0.969645016425977, 1.0352631045735556]
  panda_joint3: [3.150215214414121, 1.1344212766680295]
  panda_joint4: [-4.421384974364223, 6.682398327035377]
  panda_joint5: [-3.547337429683309, -1.7956645886408746]
  panda_joint6: [3.8022243180528084, 0.529923802286505]
  panda_joint7: [0.5038760665985208, -0.14095493394040398]
  panda_finger_joint1: [-0.002155281757027282, -0.022733121354923155]
  panda_finger_joint2: [0.005635454048704901, -0.00296199803688725]
control: {basis: legendre, degree: 3}
bounds:
- {joint: panda_joint7, quantity: position, lower: 0.41340417000842916, upper: 0.9850718965900915}
- {joint: panda_finger_joint2, quantity: acceleration, lower: -0.0031491898923847153, upper: 0.002312521345920387}
solver: {tolerance: 0.0001}
