# corpus task 124-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds none, 0 obstacles, far (passive excursion 1.344)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
horizon: 2.32
start:
  shoulder_pan_joint: [-0.6535, 0.0]
  shoulder_lift_joint: [-1.7844, 0.0]
  elbow_joint: [1.6765, 0.0]
  wrist_1_joint: [-1.6545, 0.0]
  wrist_2_joint: [-1.4897, 0.0]
  wrist_3_joint: [0.8294, 0.0]
goal:
  shoulder_pan_joint: [-1.089131996664847, -0.4027862132193887]
  shoulder_lift_joint: [-1.0908142135147054, 0.6230016254400169]
  elbow_joint: [1.4924079475232828, -0.5524877230200237]
  wrist_1_joint: [-0.31083391914472136, 1.369602675274034]
  wrist_2_joint: [-0.04898407884637337, 1.5011433435260528]
  wrist_3_joint: [1.9454988835098543, 1.0069246149762645]
control: {basis: fourier, harmonics: 3}
solver: {tolerance: 1.0e-06}
