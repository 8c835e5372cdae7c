# corpus task 307-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['acceleration', 'position', 'urdf_limit'], 0 obstacles, near (passive excursion 0.194)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.191, wrist_3_joint: 0.297}
horizon: 1.74
start:
  shoulder_pan_joint: [0.4581, 0.0]
  shoulder_lift_joint: [-1.4023, 0.0]
  elbow_joint: [1.5519, 0.0]
  wrist_1_joint: [-1.6756, 0.0]
  wrist_2_joint: [-1.8333, 0.0]
  wrist_3_joint: [0.0416, 0.0]
goal:
  frame: tool0
  position: [0.15068473776126062, 0.5547378299667111, -0.04754766658770382]
  axes: [x, y]
control: {basis: legendre, degree: 6}
bounds:
- {joint: shoulder_pan_joint, quantity: acceleration, lower: 0.09551710694058917, upper: 0.6569844908323735}
- {joint: wrist_2_joint, quantity: position, lower: -1.8440861463108464, upper: -1.6677914756408783}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
