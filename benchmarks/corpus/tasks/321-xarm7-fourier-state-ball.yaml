# corpus task 321-xarm7-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['torque', 'velocity', 'clearance'], 1 obstacles, swing-up (passive excursion 2.349)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.69
start:
  joint1: [0.9776, 0.0]
  joint2: [-0.7189, 0.0]
  joint3: [0.033, 0.0]
  joint4: [1.6488, 0.0]
  joint5: [0.2205, 0.0]
  joint6: [-0.4347, 0.0]
  joint7: [-0.5201, 0.0]
goal:
  joint1: [-0.041217395274816604, -0.40491098907675077]
  joint2: [-0.07724671723787327, 0.19787898107574706]
  joint3: [0.3306388514126875, -0.09395877084084106]
  joint4: [-0.5171059823149918, 0.22263495948899378]
  joint5: [0.13732747781862026, -0.048312703989983496]
  joint6: [-0.07416181810144379, -0.24831687675834233]
  joint7: [-1.1613680005564742, -0.23037542384552687]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint3, quantity: torque, lower: -1.033070460629169, upper: 2.3080050692131113}
- {joint: all, quantity: velocity, lower: -3.006180037677294, upper: 3.006180037677294}
- distance: [all, ball]
  lower: 0.0142
obstacles:
- name: ball
  shape: sphere
  radius: 0.048
  position: [-0.06928061347225162, 0.18015706199099701, 0.28029772569137695]
solver: {tolerance: 1.0e-06}
