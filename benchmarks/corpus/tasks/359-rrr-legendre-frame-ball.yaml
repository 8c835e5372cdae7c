# corpus task 359-rrr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['torque', 'clearance'], 1 obstacles, far (passive excursion 1.671)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
horizon: 2.82
start:
  shoulder: [-0.0733, 0.0]
  elbow: [-0.1271, 0.0]
  wrist: [0.5914, 0.0]
goal:
  frame: link3
  position: [-0.8035415914111722, 0.5375953337724878, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 7}
bounds:
- {joint: elbow, quantity: torque, lower: -0.07026481142061086, upper: 0.24202664955297354}
- distance: [all, ball]
  lower: 0.0976
obstacles:
- name: ball
  shape: sphere
  radius: 0.065
  position: [-0.24998036921261566, 0.00313289136810598, 0.0]
solver: {tolerance: 1.0e-05}
