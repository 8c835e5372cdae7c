# corpus task 249-xarm7-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['velocity', 'torque', 'urdf_limit'], 0 obstacles, far (passive excursion 1.478)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.69
start:
  joint1: [0.6002, 0.0]
  joint2: [1.154, 0.0]
  joint3: [0.4496, 0.0]
  joint4: [1.7559, 0.0]
  joint5: [-0.154, 0.0]
  joint6: [0.5505, 0.0]
  joint7: [-0.7897, 0.0]
goal:
  joint1: [-0.5433921286619247, -1.4480111200668384]
  joint2: [2.631782953259344, 0.4123945618958418]
  joint3: [1.313682983051472, 1.18429987618525]
  joint4: [-0.5752729382363799, -2.6739298126153175]
  joint5: [-0.454436285390241, 0.07387740971381868]
  joint6: [0.25715795289555127, -0.1900687859289352]
  joint7: [-0.42465360815644715, 0.26055839680243176]
control: {basis: legendre, degree: 7}
bounds:
- {joint: all, quantity: velocity, lower: -2.7370860375535244, upper: 2.7370860375535244}
- {joint: joint3, quantity: torque, lower: -2.698772323512886, upper: 14.197093626637235}
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, urdf_limit: true}
- {joint: joint6, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
