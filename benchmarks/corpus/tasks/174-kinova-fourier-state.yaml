# corpus task 174-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['velocity', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 2.276)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
horizon: 1.55
start:
  j2s6s200_joint_1: [-0.0519, 0.0]
  j2s6s200_joint_2: [3.8675, 0.0]
  j2s6s200_joint_3: [1.891, 0.0]
  j2s6s200_joint_4: [-0.2552, 0.0]
  j2s6s200_joint_5: [3.9752, 0.0]
  j2s6s200_joint_6: [-0.8419, 0.0]
goal:
  j2s6s200_joint_1: [0.7069660422320043, 0.08361958287217518]
  j2s6s200_joint_2: [1.4809337228551525, -3.9971027860688997]
  j2s6s200_joint_3: [-0.2971632047359575, -6.4493571525576865]
  j2s6s200_joint_4: [-2.9067673010992636, -3.0104198817162042]
  j2s6s200_joint_5: [3.059934379471284, -0.45230904501332425]
  j2s6s200_joint_6: [-0.8576968918595544, 0.5995678093098306]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: all, quantity: velocity, lower: -6.678440260199102, upper: 6.678440260199102}
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_5, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
