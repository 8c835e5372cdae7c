# corpus task 112-ur5-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.785)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.77
start:
  shoulder_pan_joint: [-0.1738, 0.0]
  shoulder_lift_joint: [-1.3852, 0.0]
  elbow_joint: [1.5522, 0.0]
  wrist_1_joint: [-1.5109, 0.0]
  wrist_2_joint: [-1.7821, 0.0]
  wrist_3_joint: [0.0, 0.0]
goal:
  frame: tool0
  position: [-0.11140237454180366, 0.14346746603318944, 0.12132580950630217]
  axes: [x, y, z]
control: {basis: bspline, knots: 8}
bounds:
- {joint: shoulder_lift_joint, quantity: torque, lower: -36.571608147948524, upper: 8.747161884737649}
solver: {tolerance: 1.0e-06}
