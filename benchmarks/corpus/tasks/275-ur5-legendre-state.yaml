# corpus task 275-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 3.656)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.171}
horizon: 1.78
start:
  shoulder_pan_joint: [-0.6536, 0.0]
  shoulder_lift_joint: [-1.7329, 0.0]
  elbow_joint: [1.3616, 0.0]
  wrist_1_joint: [-1.4271, 0.0]
  wrist_2_joint: [-1.889, 0.0]
  wrist_3_joint: [0.3937, 0.0]
goal:
  shoulder_pan_joint: [0.1757571218318692, 0.856732693762346]
  shoulder_lift_joint: [-1.8750525398200126, -0.29452304418728403]
  elbow_joint: [1.8671005792579671, -0.0068887401612051195]
  wrist_1_joint: [-0.6091185928683539, 0.7366282642038349]
  wrist_2_joint: [-1.9946384748413115, 0.12597638046692453]
  wrist_3_joint: [0.6587557431868134, 0.08709078626285785]
control: {basis: legendre, degree: 7}
bounds:
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
