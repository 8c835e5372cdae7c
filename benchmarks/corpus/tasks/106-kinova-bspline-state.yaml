# corpus task 106-kinova-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.948)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.191}
horizon: 1.93
start:
  j2s6s200_joint_1: [-0.4394, 0.0]
  j2s6s200_joint_2: [3.3029, 0.0]
  j2s6s200_joint_3: [1.774, 0.0]
  j2s6s200_joint_4: [0.872, 0.0]
  j2s6s200_joint_5: [1.8192, 0.0]
  j2s6s200_joint_6: [0.8842, 0.0]
goal:
  j2s6s200_joint_1: [-0.7808024426230687, -0.1659626313494592]
  j2s6s200_joint_2: [3.8735941616728753, 0.509634239244986]
  j2s6s200_joint_3: [-0.22873330964529723, -0.2048886109076849]
  j2s6s200_joint_4: [0.06438381420463314, -0.6300638797635947]
  j2s6s200_joint_5: [2.1085398185993225, 0.12743011281845873]
  j2s6s200_joint_6: [1.0651497053685701, 0.25219563128385475]
control: {basis: bspline, knots: 5}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_5, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
