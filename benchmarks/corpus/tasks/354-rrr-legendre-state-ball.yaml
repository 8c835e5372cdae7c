# corpus task 354-rrr-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['torque', 'clearance'], 1 obstacles, swing-up (passive excursion 2.022)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.279}
horizon: 2.32
start:
  shoulder: [0.8956, 0.0]
  elbow: [0.2882, 0.0]
  wrist: [-0.5837, 0.0]
goal:
  shoulder: [19.43487112736941, 14.473155443311345]
  elbow: [-29.75308973547708, -24.220445255187123]
  wrist: [1.438173332554216, 2.1024834655018725]
control: {basis: legendre, degree: 4}
bounds:
- {joint: elbow, quantity: torque, lower: -28.929206128106344, upper: 26.719516918719172}
- distance: [all, ball]
  lower: 0.0561
obstacles:
- name: ball
  shape: sphere
  radius: 0.043
  position: [0.04057952026731715, 0.8546290226170057, 0.0]
solver: {tolerance: 1.0e-05}
