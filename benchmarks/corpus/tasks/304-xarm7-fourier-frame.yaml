# corpus task 304-xarm7-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['torque', 'acceleration', 'velocity'], 0 obstacles, far (passive excursion 0.781)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.89
start:
  joint1: [-0.921, 0.0]
  joint2: [0.1888, 0.0]
  joint3: [-0.406, 0.0]
  joint4: [1.2243, 0.0]
  joint5: [-0.2623, 0.0]
  joint6: [-0.4894, 0.0]
  joint7: [0.1929, 0.0]
goal:
  frame: link_eef
  position: [0.33801413341403586, 0.04196376169358777, 0.9451991629821133]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint3, quantity: torque, lower: -28.198813165687984, upper: 5.394458418179132}
- {joint: joint4, quantity: acceleration, lower: -2.15832632886104, upper: 2.261460787219379}
- {joint: all, quantity: velocity, lower: -8.202887099974934, upper: 8.202887099974934}
solver: {tolerance: 0.0001}
