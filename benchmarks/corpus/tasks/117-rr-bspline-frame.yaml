# corpus task 117-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity'], 0 obstacles, near (passive excursion 0.226)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.207}
horizon: 2.41
start:
  shoulder: [-0.5009, 0.0]
  elbow: [0.2066, 0.0]
goal:
  frame: tip
  position: [0.02082306026623304, 0.03233262108300011, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: velocity, lower: -1.9093381658782946, upper: 1.9093381658782946}
solver: {tolerance: 1.0e-06}
