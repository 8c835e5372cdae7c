# corpus task 269-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 3.301)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.103}
horizon: 2.32
start:
  shoulder_pan_joint: [-0.1965, 0.0]
  shoulder_lift_joint: [-1.3912, 0.0]
  elbow_joint: [1.2949, 0.0]
  wrist_1_joint: [-1.579, 0.0]
  wrist_2_joint: [-1.6966, 0.0]
  wrist_3_joint: [0.5889, 0.0]
goal:
  shoulder_pan_joint: [-0.41768281592096906, -0.2450484008552103]
  shoulder_lift_joint: [-1.985462306689302, -0.3233613249205095]
  elbow_joint: [4.442725943700836, 4.645408621648907]
  wrist_1_joint: [-1.1860121436865916, 0.32790692491540635]
  wrist_2_joint: [-0.6897988261535584, 1.0509189327487398]
  wrist_3_joint: [-1.282850747008483, -1.3353681047788675]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: wrist_1_joint, quantity: torque, lower: -4.821243055694835, upper: 4.873177013087599}
solver: {tolerance: 1.0e-06}
