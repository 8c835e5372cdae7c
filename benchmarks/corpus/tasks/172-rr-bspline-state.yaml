# corpus task 172-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity', 'acceleration'], 0 obstacles, near (passive excursion 0.165)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.154}
horizon: 2.61
start:
  shoulder: [0.7839, 0.0]
  elbow: [-0.0868, 0.0]
goal:
  shoulder: [0.6193094158702974, 0.0035158026495442952]
  elbow: [0.9161160231815069, 0.3035550323573636]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -0.6205372821736447, upper: 0.6205372821736447}
- {joint: elbow, quantity: acceleration, lower: -0.3738349493416775, upper: 1.7759277339634851}
solver: {tolerance: 1.0e-05}
