# corpus task 243-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds none, 0 obstacles, swing-up (passive excursion 3.802)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
horizon: 2.94
start:
  shoulder_pan_joint: [0.2967, 0.0]
  shoulder_lift_joint: [-1.8873, 0.0]
  elbow_joint: [1.4714, 0.0]
  wrist_1_joint: [-1.6493, 0.0]
  wrist_2_joint: [-1.2185, 0.0]
  wrist_3_joint: [0.8312, 0.0]
goal:
  shoulder_pan_joint: [-2.399822611107022, -1.6437875933517883]
  shoulder_lift_joint: [-5.035740756699935, -2.163104683533751]
  elbow_joint: [4.142838258877667, 1.6596720112012218]
  wrist_1_joint: [2.1528724062079068, 1.152186988823758]
  wrist_2_joint: [0.591954903606903, 1.1619139911522207]
  wrist_3_joint: [2.9994666561625287, 1.276417236269524]
control: {basis: fourier, harmonics: 2}
solver: {tolerance: 1.0e-05}
