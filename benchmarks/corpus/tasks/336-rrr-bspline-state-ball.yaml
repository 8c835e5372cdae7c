# corpus task 336-rrr-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit', 'clearance'], 1 obstacles, near (passive excursion 0.419)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.138}
horizon: 2.18
start:
  shoulder: [-0.1698, 0.0]
  elbow: [0.081, 0.0]
  wrist: [0.2396, 0.0]
goal:
  shoulder: [0.34652192312540836, 0.6482806606309837]
  elbow: [-0.3379973517483056, -0.6986655501212038]
  wrist: [-1.292171654567315, -0.6771935699265311]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- distance: [all, ball]
  lower: 0.0878
obstacles:
- name: ball
  shape: sphere
  radius: 0.04
  position: [0.9154637477133638, 0.45620062371830905, 0.0]
solver: {tolerance: 1.0e-06}
