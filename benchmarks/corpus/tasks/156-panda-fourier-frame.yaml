# corpus task 156-panda-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['position', 'torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 2.629)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.158}
horizon: 2.04
start:
  panda_joint1: [1.7303, 0.0]
  panda_joint2: [0.2267, 0.0]
  panda_joint3: [1.0133, 0.0]
  panda_joint4: [-1.8061, 0.0]
  panda_joint5: [0.4551, 0.0]
  panda_joint6: [1.2678, 0.0]
  panda_joint7: [-0.2911, 0.0]
  panda_finger_joint1: [0.0145, 0.0]
  panda_finger_joint2: [0.0178, 0.0]
goal:
  frame: panda_hand_tcp
  position: [-0.22476464109344096, -0.6059852271297992, -0.09542334684231542]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: panda_joint2, quantity: position, lower: 0.135627858798061, upper: 2.519383121994184}
- {joint: panda_finger_joint1, quantity: torque, lower: -0.42529574087000954, upper: 0.08217817741974115}
- {joint: panda_joint5, quantity: acceleration, lower: -0.5112853694867835, upper: 1.001027294817865}
solver: {tolerance: 1.0e-06}
