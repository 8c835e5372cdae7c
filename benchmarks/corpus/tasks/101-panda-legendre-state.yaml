# corpus task 101-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['torque', 'acceleration', 'urdf_limit'], 0 obstacles, near (passive excursion 0.248)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.124}
horizon: 1.65
start:
  panda_joint1: [-1.6151, 0.0]
  panda_joint2: [-0.5348, 0.0]
  panda_joint3: [0.1639, 0.0]
  panda_joint4: [-1.4379, 0.0]
  panda_joint5: [1.6168, 0.0]
  panda_joint6: [1.7925, 0.0]
  panda_joint7: [-0.5378, 0.0]
  panda_finger_joint1: [0.0278, 0.0]
  panda_finger_joint2: [0.0202, 0.0]
goal:
  panda_joint1: [-1.0919185759693932, 0.524699673086728]
  panda_joint2: [0.641521615790387, 1.4847168925473444]
  panda_joint3: [-0.46528475920656187, -0.5400941279321378]
  panda_joint4: [-0.5457379949131375, 1.5808626388922409]
  panda_joint5: [-0.7362437495833637, -3.160437179518681]
  panda_joint6: [1.277081654917837, -0.5191373296332764]
  panda_joint7: [-0.3158579539510964, -0.28611814132783486]
  panda_finger_joint1: [0.021363264876865982, -0.006379237098519223]
  panda_finger_joint2: [0.01481763312074142, -0.009776164552868397]
control: {basis: legendre, degree: 6}
bounds:
- {joint: panda_finger_joint2, quantity: torque, lower: -0.06802725592529842, upper: -0.01615403211917673}
- {joint: panda_joint5, quantity: acceleration, lower: -4.0806009844961135, upper: -0.5565430881197854}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
