# corpus task 067-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds none, 0 obstacles, swing-up (passive excursion 2.744)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.009}
horizon: 2.79
start:
  j2s6s200_joint_1: [-0.6318, 0.0]
  j2s6s200_joint_2: [3.4971, 0.0]
  j2s6s200_joint_3: [3.5453, 0.0]
  j2s6s200_joint_4: [-0.6343, 0.0]
  j2s6s200_joint_5: [1.7446, 0.0]
  j2s6s200_joint_6: [0.074, 0.0]
goal:
  j2s6s200_joint_1: [-2.1594214180468922, -2.4382742426275716]
  j2s6s200_joint_2: [-8.143881598645814, -5.46455781087962]
  j2s6s200_joint_3: [0.8016359991245212, -12.62141998273595]
  j2s6s200_joint_4: [-12.51324235944619, -9.53965348975327]
  j2s6s200_joint_5: [1.6842539056549228, 0.9252438024626157]
  j2s6s200_joint_6: [6.786808602175853, 2.188114486997638]
control: {basis: legendre, degree: 5}
solver: {tolerance: 0.0001}
