# corpus task 141-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['torque', 'urdf_limit'], 0 obstacles, near (passive excursion 0.195)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.042}
horizon: 1.54
start:
  shoulder: [0.7405, 0.0]
  elbow: [-0.5524, 0.0]
  wrist: [-0.1902, 0.0]
goal:
  shoulder: [0.905819163408836, 0.15372842582609764]
  elbow: [-0.5550872873096077, -0.10368371785880733]
  wrist: [-0.2818411366567526, 0.05203551651144409]
control: {basis: bspline, knots: 7}
bounds:
- {joint: elbow, quantity: torque, lower: -0.1220340566189021, upper: 0.16252887348674705}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
