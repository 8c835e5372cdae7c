# corpus task 220-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['urdf_limit', 'velocity', 'torque'], 0 obstacles, swing-up (passive excursion 2.067)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.047}
horizon: 1.55
start:
  j2s6s200_joint_1: [-0.4502, 0.0]
  j2s6s200_joint_2: [3.7043, 0.0]
  j2s6s200_joint_3: [1.9002, 0.0]
  j2s6s200_joint_4: [0.0181, 0.0]
  j2s6s200_joint_5: [4.589, 0.0]
  j2s6s200_joint_6: [0.5993, 0.0]
goal:
  j2s6s200_joint_1: [0.5996510011748357, 1.6177596744994838]
  j2s6s200_joint_2: [3.3669375418468563, -0.3378275746662021]
  j2s6s200_joint_3: [0.5453111005015259, -4.69889706981404]
  j2s6s200_joint_4: [0.4512623463628773, 0.4408223369590502]
  j2s6s200_joint_5: [4.2216073783841015, -0.5469046573158121]
  j2s6s200_joint_6: [-0.40841715732267053, -1.4022555057296722]
control: {basis: legendre, degree: 5}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_5, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -5.670131099166714, upper: 5.670131099166714}
- {joint: j2s6s200_joint_2, quantity: torque, lower: -17.610588670982697, upper: 3.6466045691062576}
solver: {tolerance: 1.0e-05}
