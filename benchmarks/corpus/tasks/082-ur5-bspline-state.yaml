# corpus task 082-ur5-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['velocity'], 0 obstacles, far (passive excursion 1.99)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
horizon: 2.71
start:
  shoulder_pan_joint: [-0.3451, 0.0]
  shoulder_lift_joint: [-1.8202, 0.0]
  elbow_joint: [1.2153, 0.0]
  wrist_1_joint: [-1.7849, 0.0]
  wrist_2_joint: [-1.646, 0.0]
  wrist_3_joint: [-0.7241, 0.0]
goal:
  shoulder_pan_joint: [-0.956542594694268, -0.31636381512920575]
  shoulder_lift_joint: [-1.672858690742797, 0.18144310006870915]
  elbow_joint: [1.2260419201030053, 0.03653919298956529]
  wrist_1_joint: [0.2052552199275262, 1.4144023950939302]
  wrist_2_joint: [-1.335847197550799, 0.2075847129966421]
  wrist_3_joint: [-0.21902491732735788, 0.2278627690585545]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: velocity, lower: -1.5169326347741277, upper: 1.5169326347741277}
solver: {tolerance: 1.0e-06}
