# corpus task 008-ur5-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['acceleration'], 0 obstacles, far (passive excursion 0.535)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.296}
horizon: 2.96
start:
  shoulder_pan_joint: [0.0116, 0.0]
  shoulder_lift_joint: [-1.5922, 0.0]
  elbow_joint: [1.7498, 0.0]
  wrist_1_joint: [-1.449, 0.0]
  wrist_2_joint: [-1.7596, 0.0]
  wrist_3_joint: [0.0299, 0.0]
goal:
  frame: tool0
  position: [0.2880699791323626, 0.06086292650387931, -0.7225575793837167]
  axes: [x, y]
control: {basis: legendre, degree: 3}
bounds:
- {joint: elbow_joint, quantity: acceleration, lower: -0.9922463220277344, upper: 0.09736404073650408}
solver: {tolerance: 1.0e-06}
