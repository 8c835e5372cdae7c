# corpus task 257-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 3.205)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.273}
horizon: 2.81
start:
  j2s6s200_joint_1: [0.9025, 0.0]
  j2s6s200_joint_2: [2.8146, 0.0]
  j2s6s200_joint_3: [3.7791, 0.0]
  j2s6s200_joint_4: [-0.7248, 0.0]
  j2s6s200_joint_5: [4.0228, 0.0]
  j2s6s200_joint_6: [-0.5003, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.03387314468052008, 0.21353564429195263, 0.858773372373923]
  axes: [x, y, z]
control: {basis: legendre, degree: 5}
bounds:
- {joint: j2s6s200_joint_4, quantity: position, lower: -1.6393895645197119, upper: 6.557441469503117}
- {joint: j2s6s200_joint_4, quantity: torque, lower: -15.490164292912636, upper: 22.141182148298885}
solver: {tolerance: 1.0e-05}
