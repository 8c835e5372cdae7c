# corpus task 108-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.15)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.001}
horizon: 1.56
start:
  shoulder: [-0.0239, 0.0]
  elbow: [-0.0661, 0.0]
goal:
  shoulder: [0.12650036653904237, 0.3305248049981217]
  elbow: [-0.6189580466941296, -1.2577520576879033]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 0.0001}
