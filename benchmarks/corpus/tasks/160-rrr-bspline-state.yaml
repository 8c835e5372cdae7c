# corpus task 160-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity', 'torque'], 0 obstacles, near (passive excursion 0.328)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.99
start:
  shoulder: [0.1729, 0.0]
  elbow: [1.0763, 0.0]
  wrist: [1.1437, 0.0]
goal:
  shoulder: [-0.5873370320443597, -0.2969414227849559]
  elbow: [1.3741347119056797, -0.1011844817971365]
  wrist: [1.6338285992630914, 0.11261886125297287]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: velocity, lower: -0.41653230993934254, upper: 0.41653230993934254}
- {joint: shoulder, quantity: torque, lower: -0.41328031337569326, upper: 0.06557814045147912}
solver: {tolerance: 1.0e-06}
