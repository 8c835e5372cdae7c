# corpus task 330-ur5-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['position', 'velocity', 'clearance'], 1 obstacles, near (passive excursion 0.406)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.12, wrist_3_joint: 0.174}
horizon: 2.33
start:
  shoulder_pan_joint: [-0.0188, 0.0]
  shoulder_lift_joint: [-1.3798, 0.0]
  elbow_joint: [1.3341, 0.0]
  wrist_1_joint: [-1.3494, 0.0]
  wrist_2_joint: [-1.6905, 0.0]
  wrist_3_joint: [-0.8512, 0.0]
goal:
  shoulder_pan_joint: [0.08927974314187746, 0.10070668982187762]
  shoulder_lift_joint: [-2.3679304406272115, -0.3874771090762313]
  elbow_joint: [3.4146684613543434, 1.1752022805551783]
  wrist_1_joint: [-0.9438870792419652, 0.11814071085963593]
  wrist_2_joint: [-2.2046732484332234, -0.384254473659682]
  wrist_3_joint: [-0.8357092384843721, -0.005574869503376404]
control: {basis: bspline, knots: 4}
bounds:
- {joint: shoulder_pan_joint, quantity: position, lower: -0.11225733157030399, upper: 0.0986149030926014}
- {joint: all, quantity: velocity, lower: -1.2555143205176689, upper: 1.2555143205176689}
- distance: [all, ball]
  lower: 0.1104
obstacles:
- name: ball
  shape: sphere
  radius: 0.05
  position: [0.0630660676707871, 0.30515342993032, -0.19277052523192556]
solver: {tolerance: 1.0e-05}
