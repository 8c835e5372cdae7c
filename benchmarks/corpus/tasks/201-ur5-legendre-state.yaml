# corpus task 201-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['torque'], 0 obstacles, far (passive excursion 1.19)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.295, wrist_3_joint: 0.172}
horizon: 2.93
start:
  shoulder_pan_joint: [0.0185, 0.0]
  shoulder_lift_joint: [-1.5478, 0.0]
  elbow_joint: [1.6036, 0.0]
  wrist_1_joint: [-1.5062, 0.0]
  wrist_2_joint: [-1.2468, 0.0]
  wrist_3_joint: [0.1608, 0.0]
goal:
  shoulder_pan_joint: [2.911724723776116, 1.914110389053418]
  shoulder_lift_joint: [-0.059261136061391675, 0.5290060308040394]
  elbow_joint: [3.731463583692947, 1.3628866822539802]
  wrist_1_joint: [-2.6873369150574624, 0.1838091802289136]
  wrist_2_joint: [3.5048851859371473, 3.2984305998191665]
  wrist_3_joint: [0.2756909905761698, -0.5274601000541567]
control: {basis: legendre, degree: 7}
bounds:
- {joint: elbow_joint, quantity: torque, lower: -21.7836202071017, upper: 22.39998427536353}
solver: {tolerance: 0.0001}
