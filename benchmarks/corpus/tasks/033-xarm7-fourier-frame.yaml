# corpus task 033-xarm7-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['torque', 'position'], 0 obstacles, near (passive excursion 0.461)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 2.43
start:
  joint1: [-0.427, 0.0]
  joint2: [0.4265, 0.0]
  joint3: [0.6899, 0.0]
  joint4: [1.0526, 0.0]
  joint5: [0.7541, 0.0]
  joint6: [1.3588, 0.0]
  joint7: [0.8464, 0.0]
goal:
  frame: link_eef
  position: [0.2999329115183723, 0.5023471042334287, 0.28131125821123587]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint7, quantity: torque, lower: -1.8029393551803092, upper: 0.7344790814692077}
- {joint: joint1, quantity: position, lower: -1.1426425929521278, upper: -0.4113313305609202}
solver: {tolerance: 1.0e-05}
