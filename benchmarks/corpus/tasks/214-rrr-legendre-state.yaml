# corpus task 214-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['position', 'velocity'], 0 obstacles, swing-up (passive excursion 2.352)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.204, wrist: 0.005}
horizon: 1.66
start:
  shoulder: [0.4452, 0.0]
  elbow: [0.1068, 0.0]
  wrist: [0.8599, 0.0]
goal:
  shoulder: [6.804224622778395, 8.880108946531974]
  elbow: [0.11548571663624538, -0.9320338594248351]
  wrist: [0.11522118846052902, -4.908904717094759]
control: {basis: legendre, degree: 3}
bounds:
- {joint: wrist, quantity: position, lower: -1.9667670787847797, upper: 1.3995755811080415}
- {joint: all, quantity: velocity, lower: -16.627994236133794, upper: 16.627994236133794}
solver: {tolerance: 1.0e-05}
