# corpus task 186-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['urdf_limit', 'position', 'torque'], 0 obstacles, far (passive excursion 0.53)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.214}
horizon: 1.99
start:
  shoulder_pan_joint: [0.7358, 0.0]
  shoulder_lift_joint: [-1.3851, 0.0]
  elbow_joint: [1.8899, 0.0]
  wrist_1_joint: [-1.3753, 0.0]
  wrist_2_joint: [-1.6241, 0.0]
  wrist_3_joint: [0.0478, 0.0]
goal:
  shoulder_pan_joint: [-0.1992427813943882, -0.8816152770814655]
  shoulder_lift_joint: [-1.608217345038766, -0.1347584049876833]
  elbow_joint: [2.342621629689829, 0.476034456308472]
  wrist_1_joint: [-0.845769423977513, 0.2307732557388895]
  wrist_2_joint: [-1.1695438819420936, 0.4919336190514656]
  wrist_3_joint: [-0.04614459068447381, -0.007380949974923005]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, lower: -0.06371129895986394, upper: 0.0803163922852424}
- {joint: shoulder_pan_joint, quantity: torque, lower: -1.5457410455513863, upper: 0.4256463270552211}
solver: {tolerance: 1.0e-05}
