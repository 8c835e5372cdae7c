# corpus task 237-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds none, 0 obstacles, far (passive excursion 1.79)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.09, wrist_3_joint: 0.199}
horizon: 1.84
start:
  shoulder_pan_joint: [0.489, 0.0]
  shoulder_lift_joint: [-1.847, 0.0]
  elbow_joint: [1.5877, 0.0]
  wrist_1_joint: [-1.3542, 0.0]
  wrist_2_joint: [-1.4593, 0.0]
  wrist_3_joint: [-0.4771, 0.0]
goal:
  shoulder_pan_joint: [0.24237458138034992, -0.43970005816698526]
  shoulder_lift_joint: [-3.0611749205162795, -1.4512100418912668]
  elbow_joint: [1.776951254308402, 0.21147192329368783]
  wrist_1_joint: [0.43546734390814124, 1.8173986743123416]
  wrist_2_joint: [-1.3600195670311461, 0.31069365362552975]
  wrist_3_joint: [-0.5245938912546078, -0.05525624708089454]
control: {basis: legendre, degree: 3}
solver: {tolerance: 1.0e-05}
