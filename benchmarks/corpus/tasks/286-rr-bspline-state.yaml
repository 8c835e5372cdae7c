# corpus task 286-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration'], 0 obstacles, near (passive excursion 0.47)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.83
start:
  shoulder: [0.5516, 0.0]
  elbow: [1.4229, 0.0]
goal:
  shoulder: [-0.07373186318781684, -0.5054260408979291]
  elbow: [1.8929449358649721, 0.16614159354123095]
control: {basis: bspline, knots: 8}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -1.260048407886598, upper: 0.2696321474005401}
solver: {tolerance: 1.0e-06}
