# corpus task 255-xarm7-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['position', 'acceleration'], 0 obstacles, swing-up (passive excursion 2.18)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.72
start:
  joint1: [-0.7739, 0.0]
  joint2: [-1.2141, 0.0]
  joint3: [-0.2244, 0.0]
  joint4: [0.9111, 0.0]
  joint5: [0.8048, 0.0]
  joint6: [1.9208, 0.0]
  joint7: [0.435, 0.0]
goal:
  frame: link_eef
  position: [-0.07073177574306609, 0.21166332327982518, 0.20159869893357282]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint7, quantity: position, lower: -0.7004688721910597, upper: 0.4790403979606982}
- {joint: joint4, quantity: acceleration, lower: -2.0494114324980366, upper: 1.9454836602310568}
solver: {tolerance: 1.0e-06}
