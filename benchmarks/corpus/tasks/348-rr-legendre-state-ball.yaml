# corpus task 348-rr-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit', 'torque', 'clearance'], 1 obstacles, far (passive excursion 1.099)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 2.96
start:
  shoulder: [0.4742, 0.0]
  elbow: [0.9399, 0.0]
goal:
  shoulder: [-1.8076371844954986, -1.5865307470067282]
  elbow: [1.5104868448203543, -1.4067485344151363]
control: {basis: legendre, degree: 7}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: torque, lower: -0.7539504269692044, upper: 0.02502119860593217}
- distance: [all, ball]
  lower: 0.2577
obstacles:
- name: ball
  shape: sphere
  radius: 0.072
  position: [-0.26659627659422797, 0.42299695661564035, 0.0]
solver: {tolerance: 1.0e-06}
