# corpus task 234-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['acceleration', 'velocity'], 0 obstacles, near (passive excursion 0.36)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 2.61
start:
  shoulder: [0.5619, 0.0]
  elbow: [0.6848, 0.0]
goal:
  frame: tip
  position: [0.7820784707308128, 0.5387712375672585, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: elbow, quantity: acceleration, lower: -9.593471849228642, upper: 15.619238097557131}
- {joint: all, quantity: velocity, lower: -4.545090230352791, upper: 4.545090230352791}
solver: {tolerance: 0.0001}
