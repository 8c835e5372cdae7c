# corpus task 105-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 2.895)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.268}
horizon: 2.87
start:
  panda_joint1: [-0.6494, 0.0]
  panda_joint2: [0.3126, 0.0]
  panda_joint3: [0.6984, 0.0]
  panda_joint4: [-2.0775, 0.0]
  panda_joint5: [0.1669, 0.0]
  panda_joint6: [2.8824, 0.0]
  panda_joint7: [0.9139, 0.0]
  panda_finger_joint1: [0.0149, 0.0]
  panda_finger_joint2: [0.0135, 0.0]
goal:
  panda_joint1: [-3.5224978727089518, -1.466660560411965]
  panda_joint2: [-1.074509223906488, -0.602408956302214]
  panda_joint3: [-0.7953074984885974, -0.9970417722237759]
  panda_joint4: [-3.6318084401270863, 0.39259175775865707]
  panda_joint5: [3.205207020433636, 2.1544325245345464]
  panda_joint6: [2.618936587183785, -0.3671067971135032]
  panda_joint7: [0.9006439930549707, -0.21467562131079707]
  panda_finger_joint1: [0.015402345913499678, -2.4083614300602282e-05]
  panda_finger_joint2: [0.008586774662834348, -0.004171057940908816]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: panda_joint7, quantity: acceleration, lower: -0.7715690288346806, upper: 0.5748587988133051}
solver: {tolerance: 1.0e-06}
