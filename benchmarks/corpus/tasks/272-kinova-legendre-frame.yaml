# corpus task 272-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['torque'], 0 obstacles, far (passive excursion 1.828)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 1.67
start:
  j2s6s200_joint_1: [0.652, 0.0]
  j2s6s200_joint_2: [4.1648, 0.0]
  j2s6s200_joint_3: [1.5322, 0.0]
  j2s6s200_joint_4: [0.4098, 0.0]
  j2s6s200_joint_5: [2.0143, 0.0]
  j2s6s200_joint_6: [0.2584, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [0.004557387821517732, -0.14547050406050666, 0.16055142136399153]
  axes: [x, y, z]
control: {basis: legendre, degree: 7}
bounds:
- {joint: j2s6s200_joint_2, quantity: torque, lower: -15.430323545042265, upper: 2.638292918710905}
solver: {tolerance: 1.0e-06}
