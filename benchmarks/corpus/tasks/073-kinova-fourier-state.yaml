# corpus task 073-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['torque', 'acceleration'], 0 obstacles, swing-up (passive excursion 3.987)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.112}
horizon: 1.94
start:
  j2s6s200_joint_1: [0.1664, 0.0]
  j2s6s200_joint_2: [3.3842, 0.0]
  j2s6s200_joint_3: [2.6418, 0.0]
  j2s6s200_joint_4: [0.4818, 0.0]
  j2s6s200_joint_5: [3.0698, 0.0]
  j2s6s200_joint_6: [-0.1218, 0.0]
goal:
  j2s6s200_joint_1: [-1.5813795786216818, -2.5568767257765304]
  j2s6s200_joint_2: [6.784529939774443, 3.734041955371022]
  j2s6s200_joint_3: [5.463971895970077, 1.1097780491982534]
  j2s6s200_joint_4: [-1.6665046413858302, -1.9599785687919515]
  j2s6s200_joint_5: [3.554510395237317, 1.2349742000052029]
  j2s6s200_joint_6: [-3.204881686604485, -3.6496550938901917]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: j2s6s200_joint_1, quantity: torque, lower: -8.140997730062157, upper: 5.343083037749588}
- {joint: j2s6s200_joint_2, quantity: acceleration, lower: 0.29329932691486055, upper: 3.8524714393212727}
solver: {tolerance: 1.0e-05}
