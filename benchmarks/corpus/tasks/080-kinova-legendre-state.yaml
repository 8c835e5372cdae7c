# corpus task 080-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['position', 'acceleration', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 3.059)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.185}
horizon: 2.2
start:
  j2s6s200_joint_1: [-0.5719, 0.0]
  j2s6s200_joint_2: [3.8306, 0.0]
  j2s6s200_joint_3: [4.211, 0.0]
  j2s6s200_joint_4: [0.7924, 0.0]
  j2s6s200_joint_5: [3.7349, 0.0]
  j2s6s200_joint_6: [-0.7158, 0.0]
goal:
  j2s6s200_joint_1: [-0.6962521551636623, -0.02347970649331104]
  j2s6s200_joint_2: [7.182059995662026, 3.0528322750220616]
  j2s6s200_joint_3: [4.103637114337595, 0.11767105690620874]
  j2s6s200_joint_4: [1.6013011708515539, 0.6004268886377035]
  j2s6s200_joint_5: [2.7576931669772957, 0.011607152270417864]
  j2s6s200_joint_6: [1.0116333043141152, 1.3791838119185675]
control: {basis: legendre, degree: 7}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, lower: 3.514772549050474, upper: 7.497887446611552}
- {joint: j2s6s200_joint_4, quantity: acceleration, lower: -0.09706429624066543, upper: 0.6850284463226666}
- {joint: j2s6s200_joint_3, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
