# corpus task 009-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 3.448)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.212}
horizon: 1.69
start:
  j2s6s200_joint_1: [0.485, 0.0]
  j2s6s200_joint_2: [2.6839, 0.0]
  j2s6s200_joint_3: [1.4867, 0.0]
  j2s6s200_joint_4: [0.0667, 0.0]
  j2s6s200_joint_5: [2.1663, 0.0]
  j2s6s200_joint_6: [-0.3598, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.7726081460565206, -0.2161745095870723, 0.15520089367059495]
  axes: [x, y, z]
control: {basis: legendre, degree: 3}
solver: {tolerance: 1.0e-06}
