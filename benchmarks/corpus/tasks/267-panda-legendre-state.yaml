# corpus task 267-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['velocity', 'torque'], 0 obstacles, swing-up (passive excursion 3.046)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 1.82
start:
  panda_joint1: [0.6364, 0.0]
  panda_joint2: [0.8082, 0.0]
  panda_joint3: [0.6433, 0.0]
  panda_joint4: [-1.9022, 0.0]
  panda_joint5: [0.7416, 0.0]
  panda_joint6: [2.6486, 0.0]
  panda_joint7: [0.4399, 0.0]
  panda_finger_joint1: [0.0238, 0.0]
  panda_finger_joint2: [0.0136, 0.0]
goal:
  panda_joint1: [2.521489737149169, 2.4478319023661275]
  panda_joint2: [0.8054465391283022, -0.6394301377213915]
  panda_joint3: [0.23213382070585245, -0.0946482431169063]
  panda_joint4: [-4.498202381363471, -3.774470158914504]
  panda_joint5: [1.92052687475965, 0.7983455600200546]
  panda_joint6: [2.88910540453613, 0.4660266454845462]
  panda_joint7: [-2.606181142726585, -3.0224804098853992]
  panda_finger_joint1: [0.03723417814489371, 0.016220943792018026]
  panda_finger_joint2: [0.017124466008512362, 0.0053939070998667606]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -4.3930976331092815, upper: 4.3930976331092815}
- {joint: panda_joint2, quantity: torque, lower: -41.54544036468847, upper: 1.504310874744479}
solver: {tolerance: 1.0e-06}
