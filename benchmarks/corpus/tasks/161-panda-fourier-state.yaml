# corpus task 161-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['position', 'velocity'], 0 obstacles, far (passive excursion 1.996)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
horizon: 1.58
start:
  panda_joint1: [1.5531, 0.0]
  panda_joint2: [0.8184, 0.0]
  panda_joint3: [0.6333, 0.0]
  panda_joint4: [-1.5317, 0.0]
  panda_joint5: [-0.7229, 0.0]
  panda_joint6: [1.3383, 0.0]
  panda_joint7: [-0.9348, 0.0]
  panda_finger_joint1: [0.0156, 0.0]
  panda_finger_joint2: [0.0195, 0.0]
goal:
  panda_joint1: [8.449595905672115, 8.159657401737213]
  panda_joint2: [-0.3577196847120165, -2.848493783735186]
  panda_joint3: [-4.202441252049174, -5.897844935187115]
  panda_joint4: [-2.7283650691489747, -3.5946000093775248]
  panda_joint5: [1.8800299199586037, 4.673182833920315]
  panda_joint6: [3.8083535651799205, 3.9333117940229836]
  panda_joint7: [-1.008346978294625, 0.08514978725923174]
  panda_finger_joint1: [0.030466777561596874, 0.02782823046106852]
  panda_finger_joint2: [0.030265450491387062, 0.018133727711083365]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: panda_joint6, quantity: position, lower: 1.2076847194637044, upper: 3.938968845716216}
- {joint: all, quantity: velocity, lower: -8.758129426057591, upper: 8.758129426057591}
solver: {tolerance: 1.0e-06}
