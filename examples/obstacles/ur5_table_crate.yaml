# example-robot-data's ur5 with its first wrist joint passive (examples/ur5_passive_wrist.yaml),
# on a pedestal above a table (the half-space z <= -0.12) with a crate beside it. The plan without
# them dips the wrist into the table and sweeps the forearm through the crate; here every moving
# link keeps 0.02 m from both. Planned on the Python kernel (coal's distances); a few minutes.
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
obstacles:
  - {name: table, shape: halfspace, normal: [0, 0, 1], offset: -0.12}
  - {name: crate, shape: box, size: [0.15, 0.15, 0.15], position: [0.62, 0.38, 0.12]}
bounds:
  - {distance: [all, all], lower: 0.02}
control:
  harmonics: 3
solver:
  integrator: rk8
  steps: 100
  max_iterations: 300
  penalty_step: 1000   # one step asks the penalty to fall at most 1000-fold: the whole ask crawls here
