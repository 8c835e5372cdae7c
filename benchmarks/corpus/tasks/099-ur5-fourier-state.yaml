# corpus task 099-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.546)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.165, wrist_3_joint: 0.092}
horizon: 1.52
start:
  shoulder_pan_joint: [0.6606, 0.0]
  shoulder_lift_joint: [-1.333, 0.0]
  elbow_joint: [1.4779, 0.0]
  wrist_1_joint: [-1.3996, 0.0]
  wrist_2_joint: [-1.3231, 0.0]
  wrist_3_joint: [0.5616, 0.0]
goal:
  shoulder_pan_joint: [-2.3391480615930154, -4.7084446523472225]
  shoulder_lift_joint: [-1.1221621565665547, -0.8254930831264122]
  elbow_joint: [-1.8850298409799624, -2.6956962296225853]
  wrist_1_joint: [1.1466378389651062, 0.8427856453040261]
  wrist_2_joint: [-2.246462144687763, -0.8469785763846738]
  wrist_3_joint: [-0.216990898990741, -0.7722223069724525]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
