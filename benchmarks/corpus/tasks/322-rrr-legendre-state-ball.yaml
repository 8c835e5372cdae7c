# corpus task 322-rrr-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['acceleration', 'clearance'], 1 obstacles, far (passive excursion 0.759)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.112}
horizon: 2.3
start:
  shoulder: [0.103, 0.0]
  elbow: [0.9161, 0.0]
  wrist: [0.9489, 0.0]
goal:
  shoulder: [0.5434858945041404, 0.2383744567097328]
  elbow: [4.010560266205281, 1.7783532585490154]
  wrist: [0.18992020465738527, -0.07930614974264381]
control: {basis: legendre, degree: 7}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -0.2773481880826342, upper: 0.975615297018656}
- distance: [all, ball]
  lower: 0.1524
obstacles:
- name: ball
  shape: sphere
  radius: 0.066
  position: [-0.5099411351660262, 0.02544246637732092, 0.0]
solver: {tolerance: 0.0001}
