# corpus task 150-panda-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['urdf_limit', 'velocity'], 0 obstacles, far (passive excursion 0.54)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.092}
horizon: 2.97
start:
  panda_joint1: [0.7404, 0.0]
  panda_joint2: [0.777, 0.0]
  panda_joint3: [0.3325, 0.0]
  panda_joint4: [-1.8209, 0.0]
  panda_joint5: [-0.1929, 0.0]
  panda_joint6: [2.2772, 0.0]
  panda_joint7: [1.5492, 0.0]
  panda_finger_joint1: [0.0121, 0.0]
  panda_finger_joint2: [0.0292, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.0022312480776058574, 0.19932799217401184, -0.08041330404746988]
  axes: [x, y, z]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -0.35526914031140383, upper: 0.35526914031140383}
solver: {tolerance: 1.0e-06}
