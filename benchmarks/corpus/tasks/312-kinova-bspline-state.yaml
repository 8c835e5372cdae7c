# corpus task 312-kinova-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['velocity', 'acceleration'], 0 obstacles, swing-up (passive excursion 4.943)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 2.36
start:
  j2s6s200_joint_1: [-0.6658, 0.0]
  j2s6s200_joint_2: [2.9237, 0.0]
  j2s6s200_joint_3: [3.3948, 0.0]
  j2s6s200_joint_4: [-0.7113, 0.0]
  j2s6s200_joint_5: [1.9299, 0.0]
  j2s6s200_joint_6: [-0.9456, 0.0]
goal:
  j2s6s200_joint_1: [-0.2302818586293234, 0.029965784710030797]
  j2s6s200_joint_2: [2.847033016377709, 0.22289176975571132]
  j2s6s200_joint_3: [6.27546407427375, 8.874931484149782]
  j2s6s200_joint_4: [-1.0579350361052653, -0.12038954597960017]
  j2s6s200_joint_5: [3.0818713946578042, 0.8726044529651699]
  j2s6s200_joint_6: [-2.461363914602741, -0.5696390010987178]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -10.708761126590703, upper: 10.708761126590703}
- {joint: j2s6s200_joint_6, quantity: acceleration, lower: -3.3784411139417947, upper: 2.004854374730534}
solver: {tolerance: 1.0e-06}
