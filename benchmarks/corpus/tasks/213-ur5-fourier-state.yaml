# corpus task 213-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['torque', 'acceleration'], 0 obstacles, far (passive excursion 1.732)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.236}
horizon: 1.56
start:
  shoulder_pan_joint: [0.2959, 0.0]
  shoulder_lift_joint: [-1.2703, 0.0]
  elbow_joint: [1.4643, 0.0]
  wrist_1_joint: [-1.4343, 0.0]
  wrist_2_joint: [-1.4811, 0.0]
  wrist_3_joint: [-0.3209, 0.0]
goal:
  shoulder_pan_joint: [-1.8381345866887, -2.918922306024315]
  shoulder_lift_joint: [-6.227875792246949, -5.551891246255387]
  elbow_joint: [2.7579122406256062, 2.248542932006066]
  wrist_1_joint: [0.29819278563315127, 0.1520401215069942]
  wrist_2_joint: [-3.3102557799116243, -2.1082835730920113]
  wrist_3_joint: [1.1588453489057138, 2.2372845534484442]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: shoulder_lift_joint, quantity: torque, lower: -56.938112212650225, upper: 61.87810051614101}
- {joint: elbow_joint, quantity: acceleration, lower: -0.6962831922008141, upper: 4.1117477970801675}
solver: {tolerance: 1.0e-06}
