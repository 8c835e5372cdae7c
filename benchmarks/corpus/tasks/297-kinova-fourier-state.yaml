# corpus task 297-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 3.287)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 2.57
start:
  j2s6s200_joint_1: [-0.7999, 0.0]
  j2s6s200_joint_2: [4.2522, 0.0]
  j2s6s200_joint_3: [2.7741, 0.0]
  j2s6s200_joint_4: [0.0208, 0.0]
  j2s6s200_joint_5: [2.9761, 0.0]
  j2s6s200_joint_6: [-0.2037, 0.0]
goal:
  j2s6s200_joint_1: [-9.145514868543241, -7.665274013573413]
  j2s6s200_joint_2: [8.186228282278304, 4.773656298564122]
  j2s6s200_joint_3: [2.6262748224578067, 8.977402359183431]
  j2s6s200_joint_4: [-8.000356019471866, -9.245330355708086]
  j2s6s200_joint_5: [1.6782212213011425, -1.0846908738529173]
  j2s6s200_joint_6: [7.198218895811517, 6.373991994205524]
control: {basis: fourier, harmonics: 2}
solver: {tolerance: 1.0e-06}
