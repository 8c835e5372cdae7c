# corpus task 331-ur5-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['torque', 'urdf_limit', 'clearance'], 1 obstacles, swing-up (passive excursion 2.888)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.86
start:
  shoulder_pan_joint: [0.7898, 0.0]
  shoulder_lift_joint: [-1.5922, 0.0]
  elbow_joint: [1.7093, 0.0]
  wrist_1_joint: [-1.4484, 0.0]
  wrist_2_joint: [-1.3472, 0.0]
  wrist_3_joint: [-0.5164, 0.0]
goal:
  shoulder_pan_joint: [11.800730876410803, 7.666199765476513]
  shoulder_lift_joint: [0.4882841117454329, 1.5002415998198606]
  elbow_joint: [0.20778348507347907, 1.1749389068020526]
  wrist_1_joint: [6.482193114738454, 5.195313081691759]
  wrist_2_joint: [3.060735802028229, 2.0229309859724247]
  wrist_3_joint: [-3.5312779018551557, -1.9944684806371975]
control: {basis: legendre, degree: 3}
bounds:
- {joint: wrist_2_joint, quantity: torque, lower: -14.720456427562551, upper: 13.324494722252131}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
- distance: [all, ball]
  lower: 0.1932
obstacles:
- name: ball
  shape: sphere
  radius: 0.073
  position: [0.1377742662153591, -0.07472424034500011, -0.5087363769493274]
solver: {tolerance: 1.0e-06}
