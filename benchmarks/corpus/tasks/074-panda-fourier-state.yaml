# corpus task 074-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['torque', 'urdf_limit', 'acceleration'], 0 obstacles, swing-up (passive excursion 7.436)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 1.71
start:
  panda_joint1: [-0.2358, 0.0]
  panda_joint2: [1.0442, 0.0]
  panda_joint3: [-1.0335, 0.0]
  panda_joint4: [-2.3814, 0.0]
  panda_joint5: [0.2177, 0.0]
  panda_joint6: [2.4335, 0.0]
  panda_joint7: [1.1134, 0.0]
  panda_finger_joint1: [0.0282, 0.0]
  panda_finger_joint2: [0.0241, 0.0]
goal:
  panda_joint1: [-4.060910862864647, -3.3531884191511754]
  panda_joint2: [-1.8972784845697506, -2.728567496554968]
  panda_joint3: [0.8525089940908501, 2.79036994408455]
  panda_joint4: [-6.716605112776817, -4.628849596276612]
  panda_joint5: [4.282051800507546, 3.747286324591904]
  panda_joint6: [-3.079440451203146, -5.010722125313354]
  panda_joint7: [-6.322556772990346, -10.791942188181102]
  panda_finger_joint1: [0.04697025016127834, 0.020983036781222347]
  panda_finger_joint2: [0.034439644069109786, 0.0013789169016379412]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: panda_joint4, quantity: torque, lower: -16.452375191909514, upper: 5.856190376384016}
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: acceleration, lower: -0.3870026073881721, upper: 3.479464099489853}
solver: {tolerance: 1.0e-06}
