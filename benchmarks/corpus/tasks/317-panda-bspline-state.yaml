# corpus task 317-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds none, 0 obstacles, swing-up (passive excursion 5.099)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.152}
horizon: 2.41
start:
  panda_joint1: [-1.3791, 0.0]
  panda_joint2: [-0.1849, 0.0]
  panda_joint3: [0.5857, 0.0]
  panda_joint4: [-0.7784, 0.0]
  panda_joint5: [-0.9333, 0.0]
  panda_joint6: [1.2509, 0.0]
  panda_joint7: [-0.4753, 0.0]
  panda_finger_joint1: [0.0102, 0.0]
  panda_finger_joint2: [0.0274, 0.0]
goal:
  panda_joint1: [-1.7677961276041745, -0.2223270270485684]
  panda_joint2: [-0.2064731649076277, 0.13348859975647695]
  panda_joint3: [1.1881689979723784, 0.35693952524710065]
  panda_joint4: [-3.1025923799358224, -8.261046066617881]
  panda_joint5: [-0.888151194193095, 0.06307183691275753]
  panda_joint6: [0.9675699291242525, -0.0626023715034402]
  panda_joint7: [-0.6459627013658709, -0.04162856509754595]
  panda_finger_joint1: [0.007591768158177934, -0.0012910281205458663]
  panda_finger_joint2: [0.023438924367315032, -0.0026923969706842536]
control: {basis: bspline, knots: 6}
solver: {tolerance: 1.0e-05}
