# corpus task 056-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['position', 'urdf_limit', 'acceleration'], 0 obstacles, near (passive excursion 0.275)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.164}
horizon: 2.41
start:
  shoulder: [-0.9684, 0.0]
  elbow: [0.1748, 0.0]
goal:
  shoulder: [-0.5401395503626425, 0.8110889663944787]
  elbow: [-0.10027113076717475, -0.9404119787414424]
control: {basis: legendre, degree: 7}
bounds:
- {joint: elbow, quantity: position, lower: -0.16787919061559542, upper: 0.24240805984842068}
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: acceleration, lower: -0.6271415170300982, upper: 2.5953707390222864}
solver: {tolerance: 1.0e-06}
