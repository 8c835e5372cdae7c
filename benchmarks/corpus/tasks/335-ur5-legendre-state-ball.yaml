# corpus task 335-ur5-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['velocity', 'clearance'], 1 obstacles, far (passive excursion 1.495)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.05, wrist_3_joint: 0.141}
horizon: 2.98
start:
  shoulder_pan_joint: [0.5312, 0.0]
  shoulder_lift_joint: [-1.4067, 0.0]
  elbow_joint: [1.6489, 0.0]
  wrist_1_joint: [-1.2395, 0.0]
  wrist_2_joint: [-1.6651, 0.0]
  wrist_3_joint: [-0.7398, 0.0]
goal:
  shoulder_pan_joint: [14.595670468547185, 8.548133631808948]
  shoulder_lift_joint: [2.4562690744918814, 2.117577163362361]
  elbow_joint: [0.496966183100462, -1.6520827456301737]
  wrist_1_joint: [-2.7347744287713565, -2.0690131053914103]
  wrist_2_joint: [2.186969670278561, 2.529692164025295]
  wrist_3_joint: [0.10118228978303506, -0.737878654141358]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -9.154869911423338, upper: 9.154869911423338}
- distance: [all, ball]
  lower: 0.1214
obstacles:
- name: ball
  shape: sphere
  radius: 0.053
  position: [-0.16027963092129624, 0.8810789881035226, -0.07040393425799645]
solver: {tolerance: 0.0001}
