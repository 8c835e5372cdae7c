# corpus task 244-xarm7-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 2.596)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 2.61
start:
  joint1: [-0.4241, 0.0]
  joint2: [-0.2387, 0.0]
  joint3: [-0.4275, 0.0]
  joint4: [2.1608, 0.0]
  joint5: [0.5426, 0.0]
  joint6: [1.0071, 0.0]
  joint7: [-0.5058, 0.0]
goal:
  joint1: [-2.3469171185732103, -1.2446006796831801]
  joint2: [2.270667766017223, 0.17675975986086054]
  joint3: [0.25823009246680045, 0.8997745075561407]
  joint4: [-9.681388164062154, -9.403136149713841]
  joint5: [-7.4994334408076, -7.441537731467638]
  joint6: [1.192586046238426, 0.30002433513713556]
  joint7: [-4.264433344659964, -2.580181715865812]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -9.909764759655639, upper: 9.909764759655639}
solver: {tolerance: 1.0e-06}
