# corpus task 176-kinova-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.29)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.049}
horizon: 1.96
start:
  j2s6s200_joint_1: [0.1627, 0.0]
  j2s6s200_joint_2: [1.8892, 0.0]
  j2s6s200_joint_3: [2.9801, 0.0]
  j2s6s200_joint_4: [-0.7025, 0.0]
  j2s6s200_joint_5: [2.0464, 0.0]
  j2s6s200_joint_6: [-0.757, 0.0]
goal:
  j2s6s200_joint_1: [2.234469118256098, 3.046379658179508]
  j2s6s200_joint_2: [1.4717884011220335, -0.8156915131975843]
  j2s6s200_joint_3: [0.31531366104633207, -2.304543278097264]
  j2s6s200_joint_4: [1.9424388442922, 2.3623140779549345]
  j2s6s200_joint_5: [0.049035914438528255, 1.9774871937186762]
  j2s6s200_joint_6: [2.768691802003232, 1.5581865264103045]
control: {basis: legendre, degree: 7}
bounds:
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
