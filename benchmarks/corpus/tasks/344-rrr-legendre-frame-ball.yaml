# corpus task 344-rrr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity', 'position', 'clearance'], 1 obstacles, far (passive excursion 1.098)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.26}
horizon: 2.86
start:
  shoulder: [0.0274, 0.0]
  elbow: [0.613, 0.0]
  wrist: [-0.9564, 0.0]
goal:
  frame: link3
  position: [0.33903910467918064, 0.8746011068904351, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: velocity, lower: -3.019824572100601, upper: 3.019824572100601}
- {joint: shoulder, quantity: position, lower: -5.981654223523686, upper: 0.8168721632973172}
- distance: [all, ball]
  lower: 0.0523
obstacles:
- name: ball
  shape: sphere
  radius: 0.056
  position: [0.6304076928332988, 0.3021620629211589, 0.0]
solver: {tolerance: 1.0e-05}
