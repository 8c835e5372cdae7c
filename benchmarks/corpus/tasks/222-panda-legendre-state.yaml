# corpus task 222-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint2', 'panda_joint6'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 4.395)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint2, panda_joint6]
  friction: {panda_joint2: 0.034, panda_joint6: 0.224}
horizon: 2.43
start:
  panda_joint1: [-0.1527, 0.0]
  panda_joint2: [0.9312, 0.0]
  panda_joint3: [0.1773, 0.0]
  panda_joint4: [-2.2577, 0.0]
  panda_joint5: [-1.7014, 0.0]
  panda_joint6: [2.466, 0.0]
  panda_joint7: [1.6436, 0.0]
  panda_finger_joint1: [0.026, 0.0]
  panda_finger_joint2: [0.0109, 0.0]
goal:
  panda_joint1: [-2.9529223250664187, -5.361612140481397]
  panda_joint2: [5.326456537315598, 12.782012973132577]
  panda_joint3: [5.273823539470978, 5.976870478987946]
  panda_joint4: [1.4709512177850208, 3.6076562518563695]
  panda_joint5: [-12.70105790175156, -8.615541862519883]
  panda_joint6: [1.0759741941176053, 17.10383281770972]
  panda_joint7: [0.7803623344940882, 1.678252711035227]
  panda_finger_joint1: [0.0001959680841521885, -0.03799381928772246]
  panda_finger_joint2: [-0.08243899744862435, -0.06998984575026707]
control: {basis: legendre, degree: 7}
bounds:
- {joint: panda_joint5, quantity: position, lower: -15.794850405303853, upper: 1.396249960671979}
- {joint: panda_finger_joint2, quantity: torque, lower: -0.4530517952716189, upper: 0.6861154759241426}
solver: {tolerance: 1.0e-05}
