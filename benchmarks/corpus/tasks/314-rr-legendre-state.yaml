# corpus task 314-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'velocity'], 0 obstacles, swing-up (passive excursion 2.075)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.102}
horizon: 2.46
start:
  shoulder: [-0.9657, 0.0]
  elbow: [0.4813, 0.0]
goal:
  shoulder: [8.190710556236425, 16.423200305567676]
  elbow: [0.11430947364207808, -2.7226850072593836]
control: {basis: legendre, degree: 4}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -11.629314530975657, upper: 24.459131652721446}
- {joint: all, quantity: velocity, lower: -18.20009523565863, upper: 18.20009523565863}
solver: {tolerance: 1.0e-05}
