# corpus task 230-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit', 'velocity'], 0 obstacles, far (passive excursion 0.889)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.185}
horizon: 2.14
start:
  shoulder: [-0.0077, 0.0]
  elbow: [0.3208, 0.0]
goal:
  frame: tip
  position: [-0.320046687559561, 0.9050101916344686, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: all, quantity: velocity, lower: -3.170273753165811, upper: 3.170273753165811}
solver: {tolerance: 0.0001}
