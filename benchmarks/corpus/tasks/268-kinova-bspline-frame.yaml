# corpus task 268-kinova-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 6.658)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 2.0
start:
  j2s6s200_joint_1: [-0.3615, 0.0]
  j2s6s200_joint_2: [3.9487, 0.0]
  j2s6s200_joint_3: [3.742, 0.0]
  j2s6s200_joint_4: [0.351, 0.0]
  j2s6s200_joint_5: [2.9082, 0.0]
  j2s6s200_joint_6: [-0.0895, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [0.4600853536581203, -0.3510047686201406, 1.0599332758607978]
  axes: [x, y, z]
control: {basis: bspline, knots: 4}
solver: {tolerance: 1.0e-06}
