# corpus task 225-kinova-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['position'], 0 obstacles, far (passive excursion 0.95)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 2.53
start:
  j2s6s200_joint_1: [-0.011, 0.0]
  j2s6s200_joint_2: [2.0204, 0.0]
  j2s6s200_joint_3: [4.4332, 0.0]
  j2s6s200_joint_4: [-0.3894, 0.0]
  j2s6s200_joint_5: [2.1363, 0.0]
  j2s6s200_joint_6: [0.1321, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.36356807259427293, 0.3534669973464674, -0.2664948252141264]
  axes: [x, y, z]
control: {basis: bspline, knots: 5}
bounds:
- {joint: j2s6s200_joint_4, quantity: position, lower: -0.45454749905554853, upper: -0.2759013444128729}
solver: {tolerance: 1.0e-06}
