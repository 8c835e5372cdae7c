# corpus task 218-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['position'], 0 obstacles, far (passive excursion 0.736)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.151}
horizon: 2.02
start:
  shoulder: [-0.9494, 0.0]
  elbow: [-0.7804, 0.0]
goal:
  shoulder: [-0.21308279800296068, 0.020359973321837158]
  elbow: [-8.229779518937104, -6.1586058490348545]
control: {basis: bspline, knots: 5}
bounds:
- {joint: elbow, quantity: position, lower: -8.458384741971551, upper: -0.5517947769655529}
solver: {tolerance: 1.0e-05}
