# corpus task 163-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['velocity', 'position', 'acceleration'], 0 obstacles, swing-up (passive excursion 2.447)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.288}
horizon: 1.88
start:
  j2s6s200_joint_1: [-0.4514, 0.0]
  j2s6s200_joint_2: [4.1266, 0.0]
  j2s6s200_joint_3: [4.7174, 0.0]
  j2s6s200_joint_4: [0.5617, 0.0]
  j2s6s200_joint_5: [4.4891, 0.0]
  j2s6s200_joint_6: [0.9626, 0.0]
goal:
  j2s6s200_joint_1: [-0.8477218218817965, -0.790553297771073]
  j2s6s200_joint_2: [4.1093088974178755, -0.10199420272505286]
  j2s6s200_joint_3: [4.137450609116545, -0.5708926445763151]
  j2s6s200_joint_4: [0.182437918192506, -0.25579514385748114]
  j2s6s200_joint_5: [6.343718084555537, -0.5346800067139904]
  j2s6s200_joint_6: [0.4157860494686498, -0.269468135549459]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -7.344945599122872, upper: 7.344945599122872}
- {joint: j2s6s200_joint_4, quantity: position, lower: 0.1628798124243473, upper: 0.585585712032309}
- {joint: j2s6s200_joint_3, quantity: acceleration, lower: -1.1150157895613448, upper: 0.1850883943593221}
solver: {tolerance: 1.0e-06}
