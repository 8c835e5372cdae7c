# corpus task 170-rrr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['acceleration'], 0 obstacles, far (passive excursion 0.743)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.19}
horizon: 1.59
start:
  shoulder: [-0.4322, 0.0]
  elbow: [-0.1479, 0.0]
  wrist: [0.8964, 0.0]
goal:
  frame: link3
  position: [0.25230421405104103, 1.1057168208467265, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: elbow, quantity: acceleration, lower: -2.3016099754542445, upper: 1.7603970462171867}
solver: {tolerance: 0.0001}
