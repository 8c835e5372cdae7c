# corpus task 037-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque', 'urdf_limit'], 0 obstacles, far (passive excursion 0.708)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.93
start:
  shoulder: [0.659, 0.0]
  elbow: [0.9595, 0.0]
goal:
  shoulder: [0.17088025022926007, -0.513931096934693]
  elbow: [1.667734534562874, 0.5197204433782543]
control: {basis: legendre, degree: 5}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.09801769658257739, upper: -0.017114292446551622}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
