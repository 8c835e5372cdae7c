# corpus task 181-ur5-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 6.03)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.234}
horizon: 2.35
start:
  shoulder_pan_joint: [-0.1389, 0.0]
  shoulder_lift_joint: [-1.8055, 0.0]
  elbow_joint: [1.739, 0.0]
  wrist_1_joint: [-1.3276, 0.0]
  wrist_2_joint: [-1.8484, 0.0]
  wrist_3_joint: [-0.4452, 0.0]
goal:
  frame: tool0
  position: [-0.11156582388844832, -0.2599020321667794, -0.32402704740470667]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: wrist_2_joint, quantity: torque, lower: -6.120438936176411, upper: 7.1816438564232215}
solver: {tolerance: 0.0001}
