# corpus task 167-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint2', 'panda_joint6'], bounds ['urdf_limit', 'torque'], 0 obstacles, swing-up (passive excursion 5.819)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint2, panda_joint6]
  friction: {panda_joint2: 0.277, panda_joint6: 0.28}
horizon: 2.42
start:
  panda_joint1: [-1.0871, 0.0]
  panda_joint2: [-0.1747, 0.0]
  panda_joint3: [0.3364, 0.0]
  panda_joint4: [-0.8556, 0.0]
  panda_joint5: [0.3564, 0.0]
  panda_joint6: [0.8523, 0.0]
  panda_joint7: [-1.7177, 0.0]
  panda_finger_joint1: [0.0288, 0.0]
  panda_finger_joint2: [0.0298, 0.0]
goal:
  panda_joint1: [5.5917417461145, 4.609452615407824]
  panda_joint2: [1.6018452315596747, -0.5764119556069962]
  panda_joint3: [2.017393330068299, 1.938413418243802]
  panda_joint4: [0.10618761904305443, 1.0381888409844868]
  panda_joint5: [-0.20272863158122922, 0.78022272122625]
  panda_joint6: [-3.9123782722323353, -3.7656680685603385]
  panda_joint7: [-2.2133710118094236, -1.1695550186998975]
  panda_finger_joint1: [0.041955048142405374, 0.010352691954450505]
  panda_finger_joint2: [0.07022300201040899, 0.01990795091782772]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: torque, lower: -43.8284256486667, upper: 27.333039478321332}
solver: {tolerance: 1.0e-06}
