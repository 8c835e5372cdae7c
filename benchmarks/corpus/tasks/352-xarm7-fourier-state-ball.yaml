# corpus task 352-xarm7-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['urdf_limit', 'torque', 'position', 'clearance'], 1 obstacles, swing-up (passive excursion 2.101)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.45
start:
  joint1: [0.0751, 0.0]
  joint2: [-1.0253, 0.0]
  joint3: [0.6386, 0.0]
  joint4: [1.072, 0.0]
  joint5: [0.3313, 0.0]
  joint6: [1.597, 0.0]
  joint7: [-0.815, 0.0]
goal:
  joint1: [1.5064391945830842, 1.146344269451087]
  joint2: [-0.6833136496632713, 0.5481723383356275]
  joint3: [1.5295557620723996, 0.7380237722284884]
  joint4: [-0.8378478849555182, 0.6378759321925682]
  joint5: [-6.886257874268965, -5.277311518497606]
  joint6: [3.9059412631433954, 1.7444839388389364]
  joint7: [-4.83502869281338, -3.3326489136718]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint2, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: torque, lower: -6.939898331788482, upper: 0.27217699873959195}
- {joint: joint2, quantity: position, lower: -1.0326876041457258, upper: -0.6759260455175455}
- distance: [all, ball]
  lower: 0.0233
obstacles:
- name: ball
  shape: sphere
  radius: 0.058
  position: [-0.1550174595132669, -0.01868264523130699, 0.06450645554275898]
solver: {tolerance: 1.0e-05}
