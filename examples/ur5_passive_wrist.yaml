# example-robot-data's ur5 (6 joints, gravity) with its first wrist joint unactuated, a joint whose
# motor has failed, with viscous friction 0.1 N m s/rad: the other five joints move the arm so that
# the free wrist swings into its new angle (-pi/2 -> -1.4) and stops there.
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.1}
horizon: 2.0
start:
  shoulder_pan_joint: [0, 0]
  shoulder_lift_joint: [-1.57, 0]
  elbow_joint: [1.57, 0]
  wrist_1_joint: [-1.57, 0]
  wrist_2_joint: [-1.57, 0]
  wrist_3_joint: [0, 0]
goal:
  shoulder_pan_joint: [0.5, 0]
  shoulder_lift_joint: [-1.2, 0]
  elbow_joint: [1.3, 0]
  wrist_1_joint: [-1.4, 0]
  wrist_2_joint: [-1.57, 0]
  wrist_3_joint: [0, 0]
control:
  harmonics: 3
solver:
  integrator: rk8
  steps: 100
