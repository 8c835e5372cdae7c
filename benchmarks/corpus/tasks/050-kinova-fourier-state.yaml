# corpus task 050-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['position'], 0 obstacles, swing-up (passive excursion 2.175)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.04}
horizon: 1.86
start:
  j2s6s200_joint_1: [0.2712, 0.0]
  j2s6s200_joint_2: [4.0937, 0.0]
  j2s6s200_joint_3: [1.599, 0.0]
  j2s6s200_joint_4: [-0.8321, 0.0]
  j2s6s200_joint_5: [2.376, 0.0]
  j2s6s200_joint_6: [-0.6747, 0.0]
goal:
  j2s6s200_joint_1: [0.3895599898813834, 0.02176999591886026]
  j2s6s200_joint_2: [4.781857818110516, 0.764749969976361]
  j2s6s200_joint_3: [2.494977477803329, 0.7151413333264781]
  j2s6s200_joint_4: [-0.9756382057359877, -0.19306231853256686]
  j2s6s200_joint_5: [3.40451894489899, 0.48386335374908374]
  j2s6s200_joint_6: [-0.2535831410407682, 0.623112319125783]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: j2s6s200_joint_5, quantity: position, lower: 2.3222991131784325, upper: 4.604502608785892}
solver: {tolerance: 1.0e-06}
