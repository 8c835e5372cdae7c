# corpus task 217-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 7.423)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.269}
horizon: 2.34
start:
  j2s6s200_joint_1: [-0.4696, 0.0]
  j2s6s200_joint_2: [4.3108, 0.0]
  j2s6s200_joint_3: [4.3987, 0.0]
  j2s6s200_joint_4: [0.1305, 0.0]
  j2s6s200_joint_5: [2.4235, 0.0]
  j2s6s200_joint_6: [-0.5178, 0.0]
goal:
  j2s6s200_joint_1: [-5.286579682703977, -4.14597626153705]
  j2s6s200_joint_2: [13.51943960903536, 6.8965663117579945]
  j2s6s200_joint_3: [10.37305161880947, -0.9559526463978287]
  j2s6s200_joint_4: [0.17321286607508293, 1.730122918204645]
  j2s6s200_joint_5: [7.267313002179406, 4.762421448553196]
  j2s6s200_joint_6: [-3.0348312556179833, -3.65975786653526]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-06}
