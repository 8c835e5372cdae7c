# corpus task 261-xarm7-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.53)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.4
start:
  joint1: [0.9932, 0.0]
  joint2: [0.3712, 0.0]
  joint3: [0.012, 0.0]
  joint4: [2.2022, 0.0]
  joint5: [0.7548, 0.0]
  joint6: [0.5564, 0.0]
  joint7: [-0.3579, 0.0]
goal:
  joint1: [0.6059658394022243, -0.5054938276450139]
  joint2: [-0.10714088585745425, -0.011151622897453778]
  joint3: [0.09037423750588537, 0.1954082639499441]
  joint4: [-0.3276696807394958, -0.14774836241171024]
  joint5: [1.4109613523301758, 0.3840658866466714]
  joint6: [2.109731815884075, 1.125918871343113]
  joint7: [0.1291343890191647, 0.12604146507276007]
control: {basis: legendre, degree: 7}
bounds:
- {joint: joint2, quantity: torque, lower: -27.459136596527802, upper: -0.15570841297978633}
solver: {tolerance: 0.0001}
