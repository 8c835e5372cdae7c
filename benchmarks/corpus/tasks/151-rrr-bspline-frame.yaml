# corpus task 151-rrr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['velocity'], 0 obstacles, near (passive excursion 0.044)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.087}
horizon: 2.6
start:
  shoulder: [0.9865, 0.0]
  elbow: [0.6972, 0.0]
  wrist: [0.7693, 0.0]
goal:
  frame: link3
  position: [-0.002856375234390751, 0.8358067083733398, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -0.28849771542703334, upper: 0.28849771542703334}
solver: {tolerance: 1.0e-05}
