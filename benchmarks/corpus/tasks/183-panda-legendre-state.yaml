# corpus task 183-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['position'], 0 obstacles, near (passive excursion 0.201)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.299}
horizon: 2.39
start:
  panda_joint1: [-0.6305, 0.0]
  panda_joint2: [0.217, 0.0]
  panda_joint3: [-0.6849, 0.0]
  panda_joint4: [-0.6901, 0.0]
  panda_joint5: [0.1996, 0.0]
  panda_joint6: [1.4069, 0.0]
  panda_joint7: [1.7099, 0.0]
  panda_finger_joint1: [0.0239, 0.0]
  panda_finger_joint2: [0.0228, 0.0]
goal:
  panda_joint1: [-4.081120942944559, -2.261365491989185]
  panda_joint2: [0.3531850424026182, -0.9387886944316516]
  panda_joint3: [-2.0599058850381264, -0.1295400228182666]
  panda_joint4: [-2.443784814666976, -0.6355226020102797]
  panda_joint5: [-1.2549660298167464, -0.7221131569818844]
  panda_joint6: [5.1907811159800215, 2.1052445422610644]
  panda_joint7: [1.9107933514235103, 0.20187128289862047]
  panda_finger_joint1: [-0.03771567367551676, -0.04686842665003237]
  panda_finger_joint2: [-0.03640036638066569, -0.04874765629065265]
control: {basis: legendre, degree: 6}
bounds:
- {joint: panda_joint1, quantity: position, lower: -4.154593523244636, upper: -0.5570274196999233}
solver: {tolerance: 1.0e-05}
