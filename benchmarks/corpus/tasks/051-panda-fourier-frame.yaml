# corpus task 051-panda-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds none, 0 obstacles, swing-up (passive excursion 4.686)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 2.89
start:
  panda_joint1: [-0.2296, 0.0]
  panda_joint2: [-0.3571, 0.0]
  panda_joint3: [-0.9368, 0.0]
  panda_joint4: [-1.4272, 0.0]
  panda_joint5: [-0.9265, 0.0]
  panda_joint6: [1.2883, 0.0]
  panda_joint7: [1.4915, 0.0]
  panda_finger_joint1: [0.0112, 0.0]
  panda_finger_joint2: [0.0138, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.1226507339735745, -0.06573473037436153, -0.21240899345537873]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 4}
solver: {tolerance: 1.0e-05}
