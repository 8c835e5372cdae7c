# corpus task 291-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity'], 0 obstacles, near (passive excursion 0.059)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.42
start:
  shoulder: [0.6678, 0.0]
  elbow: [-0.5521, 0.0]
goal:
  frame: tip
  position: [0.8828368773821558, 0.3609018074252188, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 4}
bounds:
- {joint: all, quantity: velocity, lower: -0.36171281078877904, upper: 0.36171281078877904}
solver: {tolerance: 1.0e-06}
