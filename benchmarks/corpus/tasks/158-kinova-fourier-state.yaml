# corpus task 158-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 3.582)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.286}
horizon: 2.56
start:
  j2s6s200_joint_1: [-0.5632, 0.0]
  j2s6s200_joint_2: [3.5958, 0.0]
  j2s6s200_joint_3: [2.6504, 0.0]
  j2s6s200_joint_4: [0.9226, 0.0]
  j2s6s200_joint_5: [3.1653, 0.0]
  j2s6s200_joint_6: [0.6357, 0.0]
goal:
  j2s6s200_joint_1: [0.8769052275611056, 0.9908233417568643]
  j2s6s200_joint_2: [3.9378446053987135, 0.244201774422865]
  j2s6s200_joint_3: [0.7094289426270246, 3.506389059094311]
  j2s6s200_joint_4: [-0.7141618370679476, -1.2023514243877114]
  j2s6s200_joint_5: [3.1593775387, -0.02924633717239361]
  j2s6s200_joint_6: [-1.0265049649827924, -0.9299384564781512]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: j2s6s200_joint_1, quantity: torque, lower: -2.27169616580119, upper: 2.427218976867126}
- {joint: j2s6s200_joint_1, quantity: acceleration, lower: -0.048260490058765655, upper: 0.872428171781213}
solver: {tolerance: 1.0e-06}
