# corpus task 229-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['acceleration', 'urdf_limit', 'velocity'], 0 obstacles, far (passive excursion 1.387)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.062}
horizon: 2.88
start:
  shoulder: [0.3292, 0.0]
  elbow: [0.0524, 0.0]
  wrist: [-0.9198, 0.0]
goal:
  shoulder: [-3.294233672356038, 0.3419278963741646]
  elbow: [-4.634300603582497, -2.8559624402063353]
  wrist: [-0.08674987755953247, -0.5407070626189479]
control: {basis: bspline, knots: 5}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -11.630813425366068, upper: 4.715080213212982}
- {joint: all, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -2.9484795439058784, upper: 2.9484795439058784}
solver: {tolerance: 1.0e-05}
