# corpus task 296-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['urdf_limit', 'acceleration', 'position'], 0 obstacles, swing-up (passive excursion 4.442)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.241}
horizon: 1.75
start:
  j2s6s200_joint_1: [-0.356, 0.0]
  j2s6s200_joint_2: [4.1054, 0.0]
  j2s6s200_joint_3: [3.7893, 0.0]
  j2s6s200_joint_4: [0.4364, 0.0]
  j2s6s200_joint_5: [2.1156, 0.0]
  j2s6s200_joint_6: [-0.0849, 0.0]
goal:
  j2s6s200_joint_1: [-0.24114956549889807, 0.5828464338725423]
  j2s6s200_joint_2: [4.690006064019778, 0.6820287067029177]
  j2s6s200_joint_3: [2.1023975933254633, 5.722967341269527]
  j2s6s200_joint_4: [-0.9575624687544663, -1.369640929971914]
  j2s6s200_joint_5: [2.4453672807095312, 0.7203858862798916]
  j2s6s200_joint_6: [-0.5166608909476454, -0.187710137534792]
control: {basis: legendre, degree: 6}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_5, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_1, quantity: acceleration, lower: -0.4240822163380631, upper: 1.5910979507258103}
- {joint: j2s6s200_joint_3, quantity: position, lower: -0.9991175921028717, upper: 4.1352576942747445}
solver: {tolerance: 1.0e-06}
