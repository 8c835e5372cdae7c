# corpus task 211-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 6.956)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.62
start:
  shoulder_pan_joint: [0.7585, 0.0]
  shoulder_lift_joint: [-1.3776, 0.0]
  elbow_joint: [1.4953, 0.0]
  wrist_1_joint: [-1.2341, 0.0]
  wrist_2_joint: [-1.7918, 0.0]
  wrist_3_joint: [0.6548, 0.0]
goal:
  frame: tool0
  position: [-0.5097611357857247, 0.15056638817509582, 0.5849983521185653]
  axes: [x, y]
control: {basis: legendre, degree: 4}
bounds:
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
