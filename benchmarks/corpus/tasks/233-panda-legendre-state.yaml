# corpus task 233-panda-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['acceleration', 'urdf_limit', 'position'], 0 obstacles, swing-up (passive excursion 2.993)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.206}
horizon: 2.31
start:
  panda_joint1: [0.2916, 0.0]
  panda_joint2: [-0.8967, 0.0]
  panda_joint3: [1.3432, 0.0]
  panda_joint4: [-1.9674, 0.0]
  panda_joint5: [0.6962, 0.0]
  panda_joint6: [2.0792, 0.0]
  panda_joint7: [1.6855, 0.0]
  panda_finger_joint1: [0.0268, 0.0]
  panda_finger_joint2: [0.0275, 0.0]
goal:
  panda_joint1: [-1.3291007589018056, -1.2977032857689093]
  panda_joint2: [-0.11050218384751852, 0.37890632992446815]
  panda_joint3: [1.8882209144334692, 0.6362476016727157]
  panda_joint4: [-4.182731501980569, -3.9069294423286145]
  panda_joint5: [0.7792019111273769, -0.05162739537812035]
  panda_joint6: [2.6496764578496044, 0.29258889558291495]
  panda_joint7: [0.16800098706505795, -1.273156150625257]
  panda_finger_joint1: [0.06110684572301979, 0.028947944931060864]
  panda_finger_joint2: [0.010067640331174228, -0.014102740578322202]
control: {basis: legendre, degree: 5}
bounds:
- {joint: panda_joint5, quantity: acceleration, lower: -0.3505901535862877, upper: 0.6231073398253202}
- {joint: panda_joint1, quantity: position, urdf_limit: true}
- {joint: panda_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: position, urdf_limit: true}
- {joint: panda_joint6, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, lower: 0.05501748910841707, upper: 1.7984834979566409}
solver: {tolerance: 1.0e-06}
