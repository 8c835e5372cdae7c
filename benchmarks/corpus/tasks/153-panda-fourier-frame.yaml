# corpus task 153-panda-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['position', 'acceleration'], 0 obstacles, far (passive excursion 1.593)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 2.43
start:
  panda_joint1: [-0.46, 0.0]
  panda_joint2: [0.6182, 0.0]
  panda_joint3: [-0.9732, 0.0]
  panda_joint4: [-0.7267, 0.0]
  panda_joint5: [0.0364, 0.0]
  panda_joint6: [1.0962, 0.0]
  panda_joint7: [1.7342, 0.0]
  panda_finger_joint1: [0.026, 0.0]
  panda_finger_joint2: [0.0222, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.6480694913699342, 0.004989912058058599, 0.6764425387514091]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: panda_joint4, quantity: position, lower: -0.9760352485731112, upper: 4.663375116121184}
- {joint: panda_joint2, quantity: acceleration, lower: -3.9533377610502156, upper: -0.8220665229858581}
solver: {tolerance: 1.0e-06}
