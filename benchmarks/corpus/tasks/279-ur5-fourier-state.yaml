# corpus task 279-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['velocity', 'position'], 0 obstacles, swing-up (passive excursion 6.494)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.4
start:
  shoulder_pan_joint: [0.2804, 0.0]
  shoulder_lift_joint: [-1.7612, 0.0]
  elbow_joint: [1.6223, 0.0]
  wrist_1_joint: [-1.6603, 0.0]
  wrist_2_joint: [-1.6428, 0.0]
  wrist_3_joint: [-0.6437, 0.0]
goal:
  shoulder_pan_joint: [15.686652180144385, 10.915074326757766]
  shoulder_lift_joint: [-16.04808573836495, -12.343362648624378]
  elbow_joint: [5.58728025819862, 12.360575470959965]
  wrist_1_joint: [-7.789966112346882, -2.5937738011938802]
  wrist_2_joint: [-15.217824507517372, -10.740870737279973]
  wrist_3_joint: [6.5985944703743, 4.825834183857969]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: velocity, lower: -17.636375348574386, upper: 17.636375348574386}
- {joint: wrist_2_joint, quantity: position, lower: -16.96986222974687, upper: 0.10923772222949868}
solver: {tolerance: 1.0e-06}
