# corpus task 087-panda-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['torque'], 0 obstacles, far (passive excursion 0.582)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.009}
horizon: 2.92
start:
  panda_joint1: [0.7328, 0.0]
  panda_joint2: [-0.109, 0.0]
  panda_joint3: [-0.005, 0.0]
  panda_joint4: [-1.052, 0.0]
  panda_joint5: [0.2549, 0.0]
  panda_joint6: [1.5767, 0.0]
  panda_joint7: [-1.0913, 0.0]
  panda_finger_joint1: [0.0227, 0.0]
  panda_finger_joint2: [0.022, 0.0]
goal:
  frame: panda_hand_tcp
  position: [0.05712234649620215, 0.5506447447214129, 0.6905338321613588]
  axes: [x, y, z]
control: {basis: bspline, knots: 7}
bounds:
- {joint: panda_finger_joint2, quantity: torque, lower: -0.09508502428432283, upper: -0.021572989886521527}
solver: {tolerance: 1.0e-05}
