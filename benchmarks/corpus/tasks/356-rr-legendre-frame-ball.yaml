# corpus task 356-rr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['clearance'], 1 obstacles, far (passive excursion 0.626)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.039}
horizon: 1.43
start:
  shoulder: [-0.7748, 0.0]
  elbow: [0.8187, 0.0]
goal:
  frame: tip
  position: [0.020086174024802728, -0.251195445036957, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 4}
bounds:
- distance: [all, ball]
  lower: 0.0361
obstacles:
- name: ball
  shape: sphere
  radius: 0.068
  position: [0.6920463866470972, -0.09266716862143015, 0.0]
solver: {tolerance: 1.0e-05}
