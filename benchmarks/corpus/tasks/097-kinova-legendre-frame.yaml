# corpus task 097-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['position'], 0 obstacles, swing-up (passive excursion 3.031)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.116}
horizon: 2.87
start:
  j2s6s200_joint_1: [-0.6751, 0.0]
  j2s6s200_joint_2: [1.9814, 0.0]
  j2s6s200_joint_3: [2.1374, 0.0]
  j2s6s200_joint_4: [-0.9405, 0.0]
  j2s6s200_joint_5: [2.2413, 0.0]
  j2s6s200_joint_6: [0.1446, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.9427936251113027, -0.009239426456765766, 0.27228522097756236]
  axes: [x, y, z]
control: {basis: legendre, degree: 5}
bounds:
- {joint: j2s6s200_joint_4, quantity: position, lower: -1.6137681124930925, upper: 4.94189625751935}
solver: {tolerance: 1.0e-06}
