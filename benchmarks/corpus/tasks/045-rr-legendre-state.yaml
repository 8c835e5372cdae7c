# corpus task 045-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.429)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 2.24
start:
  shoulder: [0.2383, 0.0]
  elbow: [-0.7935, 0.0]
goal:
  shoulder: [-0.19117112581491502, -0.19071288488173352]
  elbow: [0.7989063689295498, 0.7542329417275336]
control: {basis: legendre, degree: 6}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
