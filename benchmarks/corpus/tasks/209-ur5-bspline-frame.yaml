# corpus task 209-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['position', 'torque', 'urdf_limit'], 0 obstacles, far (passive excursion 1.124)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.289, wrist_3_joint: 0.077}
horizon: 2.57
start:
  shoulder_pan_joint: [0.2287, 0.0]
  shoulder_lift_joint: [-1.7873, 0.0]
  elbow_joint: [1.5039, 0.0]
  wrist_1_joint: [-1.7563, 0.0]
  wrist_2_joint: [-1.3677, 0.0]
  wrist_3_joint: [-0.1508, 0.0]
goal:
  frame: tool0
  position: [-0.007916044978555227, 0.2318344815586098, 0.5874352983563945]
  axes: [x, y]
control: {basis: bspline, knots: 7}
bounds:
- {joint: wrist_2_joint, quantity: position, lower: -1.3731968589203605, upper: -1.235919657492432}
- {joint: shoulder_pan_joint, quantity: torque, lower: -0.13544570319722288, upper: 0.4503979258681535}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
