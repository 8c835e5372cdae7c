# corpus task 289-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['torque'], 0 obstacles, near (passive excursion 0.265)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.132}
horizon: 2.51
start:
  panda_joint1: [-0.7243, 0.0]
  panda_joint2: [0.1106, 0.0]
  panda_joint3: [-0.5723, 0.0]
  panda_joint4: [-1.7829, 0.0]
  panda_joint5: [-0.903, 0.0]
  panda_joint6: [2.7839, 0.0]
  panda_joint7: [-1.6994, 0.0]
  panda_finger_joint1: [0.0291, 0.0]
  panda_finger_joint2: [0.0196, 0.0]
goal:
  panda_joint1: [-0.8161215445613687, 0.11365313070965977]
  panda_joint2: [0.9976394821721621, 0.7885092785935892]
  panda_joint3: [0.38894584179103525, 0.7993800309059996]
  panda_joint4: [-0.6275413517975893, 0.8312638003735691]
  panda_joint5: [-1.783953562262041, -0.5869559875114703]
  panda_joint6: [1.458596092087442, -1.4760318280286793]
  panda_joint7: [-1.9639923075371004, 0.011131115453477485]
  panda_finger_joint1: [0.01787374526428708, -0.0072660009794596]
  panda_finger_joint2: [0.030558486220606276, 0.006562155489526342]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: panda_joint3, quantity: torque, lower: -3.1785755819331647, upper: 3.2588476705997165}
solver: {tolerance: 1.0e-05}
