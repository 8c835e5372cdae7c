# corpus task 131-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.362)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
horizon: 2.48
start:
  shoulder: [-0.554, 0.0]
  elbow: [-0.4846, 0.0]
  wrist: [-1.0221, 0.0]
goal:
  shoulder: [-17.109862438892467, -13.228897046612865]
  elbow: [0.30989457747631716, -7.901438136538617]
  wrist: [0.05266490079783596, 0.3320463641286171]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
