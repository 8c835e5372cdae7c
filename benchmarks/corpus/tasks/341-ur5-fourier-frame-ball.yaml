# corpus task 341-ur5-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['clearance'], 1 obstacles, swing-up (passive excursion 2.628)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.197, wrist_3_joint: 0.027}
horizon: 1.97
start:
  shoulder_pan_joint: [0.8845, 0.0]
  shoulder_lift_joint: [-1.5599, 0.0]
  elbow_joint: [1.3465, 0.0]
  wrist_1_joint: [-1.8893, 0.0]
  wrist_2_joint: [-1.4415, 0.0]
  wrist_3_joint: [0.3958, 0.0]
goal:
  frame: tool0
  position: [0.1959566842535539, -0.08105802353152036, 0.13070704892660648]
  axes: [x, y]
control: {basis: fourier, harmonics: 3}
bounds:
- distance: [all, ball]
  lower: 0.1266
obstacles:
- name: ball
  shape: sphere
  radius: 0.073
  position: [0.01396005145237912, 0.5483329014810003, 0.22185415557668933]
solver: {tolerance: 1.0e-05}
