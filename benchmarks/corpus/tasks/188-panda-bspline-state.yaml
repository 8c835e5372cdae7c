# corpus task 188-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['acceleration', 'velocity', 'position'], 0 obstacles, swing-up (passive excursion 3.963)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
horizon: 2.34
start:
  panda_joint1: [-1.2794, 0.0]
  panda_joint2: [-0.5832, 0.0]
  panda_joint3: [-0.7747, 0.0]
  panda_joint4: [-1.2305, 0.0]
  panda_joint5: [-0.948, 0.0]
  panda_joint6: [1.636, 0.0]
  panda_joint7: [0.4693, 0.0]
  panda_finger_joint1: [0.0119, 0.0]
  panda_finger_joint2: [0.0163, 0.0]
goal:
  panda_joint1: [-1.7669568149074433, -0.4639637655194167]
  panda_joint2: [-0.21384184682009763, 0.2868819942291125]
  panda_joint3: [-0.44733631616246866, 0.2554945946841512]
  panda_joint4: [-1.5288881283140336, -0.32369805098487237]
  panda_joint5: [0.5257624983515125, 1.07178769772306]
  panda_joint6: [0.6971717223266585, -0.57506676783875]
  panda_joint7: [4.432438890655092, 2.2456049167792433]
  panda_finger_joint1: [0.01596374705004182, 0.003021231323887534]
  panda_finger_joint2: [0.014785681309841273, -0.0019246554885066895]
control: {basis: bspline, knots: 7}
bounds:
- {joint: panda_finger_joint1, quantity: acceleration, lower: -0.0037002376677329153, upper: 0.005331388000823939}
- {joint: all, quantity: velocity, lower: -2.5930246573165694, upper: 2.5930246573165694}
- {joint: panda_joint5, quantity: position, lower: -1.0275310963610924, upper: 0.6033064100238977}
solver: {tolerance: 1.0e-06}
