# corpus task 128-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['position', 'acceleration', 'torque'], 0 obstacles, far (passive excursion 1.081)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.276}
horizon: 2.64
start:
  shoulder: [0.6958, 0.0]
  elbow: [-1.0317, 0.0]
goal:
  frame: tip
  position: [0.9210022627758963, 0.3887694423404988, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: elbow, quantity: position, lower: -1.4279224464625813, upper: 0.1520254570396279}
- {joint: shoulder, quantity: acceleration, lower: -4.6579136000548775, upper: 16.094237135206548}
- {joint: shoulder, quantity: torque, lower: -2.7455611257804913, upper: 12.02621967761075}
solver: {tolerance: 1.0e-06}
