# corpus task 238-xarm7-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['torque', 'position'], 0 obstacles, swing-up (passive excursion 2.482)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.8
start:
  joint1: [-0.7913, 0.0]
  joint2: [0.7177, 0.0]
  joint3: [0.3404, 0.0]
  joint4: [3.0003, 0.0]
  joint5: [0.4416, 0.0]
  joint6: [1.4724, 0.0]
  joint7: [-0.9874, 0.0]
goal:
  joint1: [-0.9947093298826749, -0.20301394473597137]
  joint2: [3.1766609801452064, -0.0771145414354714]
  joint3: [0.4595763259460831, 0.05445790968141529]
  joint4: [3.2279321632669307, 0.17938213433217204]
  joint5: [0.8272536187007836, 0.28717273356191625]
  joint6: [1.3662230708038625, -0.15710007475396204]
  joint7: [-1.2341307138284479, -0.168511409879207]
control: {basis: bspline, knots: 6}
bounds:
- {joint: joint7, quantity: torque, lower: -0.6597097383193762, upper: 0.15515270463692998}
- {joint: joint6, quantity: position, lower: 1.310155667535807, upper: 1.6221112858192874}
solver: {tolerance: 1.0e-06}
