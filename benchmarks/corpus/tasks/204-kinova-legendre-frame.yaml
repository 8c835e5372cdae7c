# corpus task 204-kinova-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['urdf_limit', 'torque'], 0 obstacles, swing-up (passive excursion 3.957)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.3}
horizon: 2.85
start:
  j2s6s200_joint_1: [0.9383, 0.0]
  j2s6s200_joint_2: [2.5688, 0.0]
  j2s6s200_joint_3: [3.0669, 0.0]
  j2s6s200_joint_4: [-0.3648, 0.0]
  j2s6s200_joint_5: [3.106, 0.0]
  j2s6s200_joint_6: [-0.2977, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [0.10464544152471736, 0.15007520596572899, 0.2993794049937938]
  axes: [x, y, z]
control: {basis: legendre, degree: 7}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_2, quantity: torque, lower: -7.224465621430703, upper: 35.79625143650382}
solver: {tolerance: 1.0e-05}
