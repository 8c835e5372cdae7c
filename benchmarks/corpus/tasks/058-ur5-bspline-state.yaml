# corpus task 058-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit', 'torque'], 0 obstacles, far (passive excursion 0.602)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
  friction: {wrist_1_joint: 0.01, wrist_3_joint: 0.254}
horizon: 1.62
start:
  shoulder_pan_joint: [0.5069, 0.0]
  shoulder_lift_joint: [-1.4274, 0.0]
  elbow_joint: [1.5992, 0.0]
  wrist_1_joint: [-1.4642, 0.0]
  wrist_2_joint: [-1.5609, 0.0]
  wrist_3_joint: [-0.8615, 0.0]
goal:
  shoulder_pan_joint: [-1.044060735280442, -1.479803974037032]
  shoulder_lift_joint: [-1.2988757997664815, 0.6774889467928741]
  elbow_joint: [2.2924331574616574, 0.7924718916360047]
  wrist_1_joint: [-0.8626758828853951, 0.4194140178689292]
  wrist_2_joint: [-0.6701080759354677, 0.8710235882725323]
  wrist_3_joint: [-0.8578283759239266, 0.20403281522145042]
control: {basis: bspline, knots: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: torque, lower: 0.1364468265407885, upper: 0.588927499921537}
solver: {tolerance: 1.0e-06}
