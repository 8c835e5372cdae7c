# corpus task 266-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity', 'position', 'torque'], 0 obstacles, near (passive excursion 0.175)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.189}
horizon: 1.28
start:
  shoulder: [0.9315, 0.0]
  elbow: [0.4276, 0.0]
goal:
  shoulder: [1.106423651994244, 0.25863302884181866]
  elbow: [-0.31640059247864777, -1.2709061059460542]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -1.3357786184666345, upper: 1.3357786184666345}
- {joint: shoulder, quantity: position, lower: 0.922941684480243, upper: 1.1140386948874383}
- {joint: elbow, quantity: torque, lower: -0.03726683042384424, upper: 0.0084744706203848}
solver: {tolerance: 1.0e-05}
