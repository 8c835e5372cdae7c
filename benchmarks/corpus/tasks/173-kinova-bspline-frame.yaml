# corpus task 173-kinova-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds none, 0 obstacles, swing-up (passive excursion 5.199)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
horizon: 1.67
start:
  j2s6s200_joint_1: [0.3022, 0.0]
  j2s6s200_joint_2: [3.1564, 0.0]
  j2s6s200_joint_3: [3.3438, 0.0]
  j2s6s200_joint_4: [-0.3788, 0.0]
  j2s6s200_joint_5: [2.7655, 0.0]
  j2s6s200_joint_6: [0.4469, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.08669534955721875, 0.23846373028596146, 0.8245019513025967]
  axes: [x, y, z]
control: {basis: bspline, knots: 4}
solver: {tolerance: 0.0001}
