# corpus task 027-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['velocity'], 0 obstacles, far (passive excursion 1.289)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.17
start:
  shoulder_pan_joint: [0.6673, 0.0]
  shoulder_lift_joint: [-1.4108, 0.0]
  elbow_joint: [1.7659, 0.0]
  wrist_1_joint: [-1.4193, 0.0]
  wrist_2_joint: [-1.3146, 0.0]
  wrist_3_joint: [-0.2888, 0.0]
goal:
  shoulder_pan_joint: [0.8628091410563243, 0.058381750655611485]
  shoulder_lift_joint: [-1.5202423640745395, -0.07399377985544497]
  elbow_joint: [1.8208649082695156, 0.025942918330117068]
  wrist_1_joint: [-0.12997605891848008, 0.9032682908338091]
  wrist_2_joint: [-1.4439963359175425, -0.04277025668608423]
  wrist_3_joint: [-0.4065065414130041, -0.22790109036557982]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: velocity, lower: -0.9579713259182668, upper: 0.9579713259182668}
solver: {tolerance: 1.0e-06}
