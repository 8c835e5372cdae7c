# corpus task 305-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint4'], bounds ['urdf_limit', 'position'], 0 obstacles, swing-up (passive excursion 2.795)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint4]
  friction: {panda_joint4: 0.149}
horizon: 1.55
start:
  panda_joint1: [0.3123, 0.0]
  panda_joint2: [0.6369, 0.0]
  panda_joint3: [0.1584, 0.0]
  panda_joint4: [-1.4678, 0.0]
  panda_joint5: [1.2443, 0.0]
  panda_joint6: [2.832, 0.0]
  panda_joint7: [0.0429, 0.0]
  panda_finger_joint1: [0.023, 0.0]
  panda_finger_joint2: [0.0297, 0.0]
goal:
  panda_joint1: [-0.04345347032543721, -0.45954448237138074]
  panda_joint2: [-0.5644716628920847, -1.6096203810087442]
  panda_joint3: [-1.0517735051338173, -1.2447438984061006]
  panda_joint4: [-2.4027880710985694, -2.055144093914719]
  panda_joint5: [2.0449171792119807, 1.113569704153498]
  panda_joint6: [3.7498816653465887, 1.2402407494751668]
  panda_joint7: [1.2890537607007015, 1.5310258357928401]
  panda_finger_joint1: [0.03059807819684473, 0.016301979100649025]
  panda_finger_joint2: [0.029760645996960534, -0.0006258031928959326]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: panda_joint1, quantity: position, urdf_limit: true}
- {joint: panda_joint2, quantity: position, urdf_limit: true}
- {joint: panda_joint3, quantity: position, urdf_limit: true}
- {joint: panda_joint5, quantity: position, urdf_limit: true}
- {joint: panda_joint7, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint1, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: position, lower: 0.029625508610000986, upper: 0.030679902734905725}
solver: {tolerance: 1.0e-05}
