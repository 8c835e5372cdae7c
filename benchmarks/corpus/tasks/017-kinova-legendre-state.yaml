# corpus task 017-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 2.244)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.258}
horizon: 2.02
start:
  j2s6s200_joint_1: [0.7638, 0.0]
  j2s6s200_joint_2: [2.0332, 0.0]
  j2s6s200_joint_3: [2.9465, 0.0]
  j2s6s200_joint_4: [0.6871, 0.0]
  j2s6s200_joint_5: [3.4632, 0.0]
  j2s6s200_joint_6: [0.7103, 0.0]
goal:
  j2s6s200_joint_1: [-0.25421773955619514, -0.9963448718853603]
  j2s6s200_joint_2: [1.674608604224989, -1.074767011222777]
  j2s6s200_joint_3: [6.996928968194411, 4.134227397740627]
  j2s6s200_joint_4: [-1.61238680828917, -3.2743671828265257]
  j2s6s200_joint_5: [3.5479894279470625, -0.27475539040185953]
  j2s6s200_joint_6: [0.8459158808770726, -0.65324468920468]
control: {basis: legendre, degree: 3}
bounds:
- {joint: j2s6s200_joint_4, quantity: acceleration, lower: -4.630075171028775, upper: 1.327295827921014}
solver: {tolerance: 1.0e-05}
