# corpus task 137-kinova-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['position'], 0 obstacles, swing-up (passive excursion 2.506)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.204}
horizon: 1.7
start:
  j2s6s200_joint_1: [0.6559, 0.0]
  j2s6s200_joint_2: [2.9299, 0.0]
  j2s6s200_joint_3: [4.4948, 0.0]
  j2s6s200_joint_4: [-0.0217, 0.0]
  j2s6s200_joint_5: [3.8446, 0.0]
  j2s6s200_joint_6: [0.7016, 0.0]
goal:
  j2s6s200_joint_1: [0.2282138132351692, -0.6251601574878068]
  j2s6s200_joint_2: [1.4403035737462317, -1.1318177541686743]
  j2s6s200_joint_3: [5.109581576852685, 0.3351002476941028]
  j2s6s200_joint_4: [0.8327369496991973, 0.713213137024318]
  j2s6s200_joint_5: [3.4594054250999027, 1.1366141540683024]
  j2s6s200_joint_6: [1.6652732384304163, 1.1009208781520852]
control: {basis: bspline, knots: 6}
bounds:
- {joint: j2s6s200_joint_1, quantity: position, lower: 0.15723685240560475, upper: 0.764580434190347}
solver: {tolerance: 1.0e-05}
