# corpus task 319-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['position', 'torque', 'velocity'], 0 obstacles, swing-up (passive excursion 5.278)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 2.94
start:
  panda_joint1: [0.8978, 0.0]
  panda_joint2: [0.973, 0.0]
  panda_joint3: [-1.0119, 0.0]
  panda_joint4: [-1.0294, 0.0]
  panda_joint5: [1.5791, 0.0]
  panda_joint6: [2.6222, 0.0]
  panda_joint7: [0.2964, 0.0]
  panda_finger_joint1: [0.0266, 0.0]
  panda_finger_joint2: [0.0237, 0.0]
goal:
  panda_joint1: [1.963404399493666, 0.3537933883404546]
  panda_joint2: [5.11255665575133, 2.5355296039788193]
  panda_joint3: [-1.325982776774055, 0.01056998909094593]
  panda_joint4: [-3.499486248576451, -1.7915307988657545]
  panda_joint5: [1.649191365418227, -0.0429109704749553]
  panda_joint6: [3.69468297856227, 0.4856528743034901]
  panda_joint7: [5.57422951234998, 2.358887744756281]
  panda_finger_joint1: [0.040106991726751855, 0.012658563415860162]
  panda_finger_joint2: [0.001419530848914185, -0.016693565388328335]
control: {basis: legendre, degree: 5}
bounds:
- {joint: panda_joint2, quantity: position, lower: 0.7645842304228887, upper: 5.320972425328441}
- {joint: panda_joint1, quantity: torque, lower: -3.208504276006255, upper: 4.712402293814522}
- {joint: all, quantity: velocity, lower: -3.9078480358847707, upper: 3.9078480358847707}
solver: {tolerance: 1.0e-06}
