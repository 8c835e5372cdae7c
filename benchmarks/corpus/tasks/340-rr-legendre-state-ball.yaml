# corpus task 340-rr-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'clearance'], 1 obstacles, near (passive excursion 0.121)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.236}
horizon: 1.04
start:
  shoulder: [0.5148, 0.0]
  elbow: [1.0736, 0.0]
goal:
  shoulder: [0.7367410432110921, 0.3799235291658227]
  elbow: [0.9527628292673805, -0.06950001765287624]
control: {basis: legendre, degree: 6}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -0.3216061596393105, upper: 0.783557870570409}
- distance: [all, ball]
  lower: 0.0539
obstacles:
- name: ball
  shape: sphere
  radius: 0.039
  position: [0.15199624066107714, 0.916776213821666, 0.0]
solver: {tolerance: 0.0001}
