# corpus task 273-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds none, 0 obstacles, swing-up (passive excursion 2.608)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.14}
horizon: 2.47
start:
  shoulder_pan_joint: [0.9819, 0.0]
  shoulder_lift_joint: [-1.3112, 0.0]
  elbow_joint: [1.5279, 0.0]
  wrist_1_joint: [-1.5677, 0.0]
  wrist_2_joint: [-1.8306, 0.0]
  wrist_3_joint: [-0.3646, 0.0]
goal:
  shoulder_pan_joint: [0.9022316618534472, 0.044302932305414745]
  shoulder_lift_joint: [-0.9800022898871293, 0.20860673755550138]
  elbow_joint: [3.6451484535481784, -1.0610991192115646]
  wrist_1_joint: [-2.1645345959207845, -0.33433381189532185]
  wrist_2_joint: [-2.064027390270683, -0.17285409712995656]
  wrist_3_joint: [-0.5397617730451639, 0.032769939552373194]
control: {basis: bspline, knots: 7}
solver: {tolerance: 1.0e-06}
