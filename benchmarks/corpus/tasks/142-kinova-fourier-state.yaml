# corpus task 142-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['urdf_limit', 'velocity'], 0 obstacles, swing-up (passive excursion 3.07)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.199}
horizon: 2.83
start:
  j2s6s200_joint_1: [-0.7993, 0.0]
  j2s6s200_joint_2: [3.2473, 0.0]
  j2s6s200_joint_3: [1.7701, 0.0]
  j2s6s200_joint_4: [-0.283, 0.0]
  j2s6s200_joint_5: [3.4519, 0.0]
  j2s6s200_joint_6: [-0.1208, 0.0]
goal:
  j2s6s200_joint_1: [-2.732149477007471, -1.21882077037484]
  j2s6s200_joint_2: [2.1562778146758643, -0.7040087679533643]
  j2s6s200_joint_3: [-0.4213311813543067, -1.5479078363777086]
  j2s6s200_joint_4: [-1.4860756687188426, -0.5792407057389355]
  j2s6s200_joint_5: [3.105603317956426, -0.04365239087879144]
  j2s6s200_joint_6: [0.2841703475944997, 0.5169277274935005]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_5, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -6.697692819414313, upper: 6.697692819414313}
solver: {tolerance: 1.0e-05}
