# corpus task 029-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['torque', 'velocity', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 5.193)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.027}
horizon: 1.81
start:
  shoulder_pan_joint: [-0.0079, 0.0]
  shoulder_lift_joint: [-1.2529, 0.0]
  elbow_joint: [1.6639, 0.0]
  wrist_1_joint: [-1.5561, 0.0]
  wrist_2_joint: [-1.2985, 0.0]
  wrist_3_joint: [0.8991, 0.0]
goal:
  shoulder_pan_joint: [-1.1921536672772488, -1.1477406888454698]
  shoulder_lift_joint: [-2.93766417274096, -2.4149756848432524]
  elbow_joint: [-0.7819571992193397, -2.458695188917183]
  wrist_1_joint: [3.636726038400082, 5.965848655270089]
  wrist_2_joint: [-0.17947391430937024, 1.7468326713245483]
  wrist_3_joint: [1.2155544915193477, 0.9973848618644353]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: shoulder_pan_joint, quantity: torque, lower: -14.621360195145089, upper: 1.8858226003578062}
- {joint: all, quantity: velocity, lower: -6.990677961504317, upper: 6.990677961504317}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
