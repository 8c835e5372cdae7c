# corpus task 094-kinova-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 3.848)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 2.07
start:
  j2s6s200_joint_1: [-0.7763, 0.0]
  j2s6s200_joint_2: [3.1728, 0.0]
  j2s6s200_joint_3: [4.5385, 0.0]
  j2s6s200_joint_4: [0.6441, 0.0]
  j2s6s200_joint_5: [3.141, 0.0]
  j2s6s200_joint_6: [0.0662, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [0.5677445705603017, 0.45011491032286494, -0.21823171592534213]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 5}
solver: {tolerance: 1.0e-05}
