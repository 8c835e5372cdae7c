# corpus task 010-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['position', 'acceleration'], 0 obstacles, far (passive excursion 0.933)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.213, wrist: 0.121}
horizon: 2.1
start:
  shoulder: [0.6542, 0.0]
  elbow: [-0.0832, 0.0]
  wrist: [1.1057, 0.0]
goal:
  shoulder: [-1.4269069989033334, -1.3009440538649824]
  elbow: [0.5745318046089006, -0.7045307595639915]
  wrist: [0.7128848065879847, -0.7633633266112877]
control: {basis: bspline, knots: 8}
bounds:
- {joint: elbow, quantity: position, lower: -0.11126938760152048, upper: 0.8696569172286509}
- {joint: shoulder, quantity: acceleration, lower: -2.2282821037871288, upper: 2.392102502518576}
solver: {tolerance: 1.0e-06}
