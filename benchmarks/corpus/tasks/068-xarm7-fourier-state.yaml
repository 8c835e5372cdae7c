# corpus task 068-xarm7-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['position', 'acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 2.208)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.07
start:
  joint1: [0.6413, 0.0]
  joint2: [0.8536, 0.0]
  joint3: [-0.3898, 0.0]
  joint4: [1.8557, 0.0]
  joint5: [-0.304, 0.0]
  joint6: [0.694, 0.0]
  joint7: [-0.478, 0.0]
goal:
  joint1: [2.071668102691593, 0.6937875024672334]
  joint2: [-0.5776468360184933, -1.2105477673443252]
  joint3: [-0.8723419273158473, -0.6922318073504184]
  joint4: [-0.3525040809734743, -0.8138453499591638]
  joint5: [1.1880817438188802, 1.0905577465269363]
  joint6: [-0.8217669834137217, -0.998213328756939]
  joint7: [-0.8414085848133339, -0.7632760788243182]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint1, quantity: position, lower: 0.6102432373107852, upper: 2.1027248653808077}
- {joint: joint6, quantity: acceleration, lower: -2.011851823311021, upper: 1.0238385068680178}
- {joint: joint1, quantity: torque, lower: -6.147675869524174, upper: 10.553104562018376}
solver: {tolerance: 0.0001}
