# corpus task 018-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'position'], 0 obstacles, far (passive excursion 0.609)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.039}
horizon: 1.82
start:
  shoulder: [0.725, 0.0]
  elbow: [-0.7232, 0.0]
goal:
  shoulder: [0.5291323671118987, -1.0505269040341567]
  elbow: [-0.11410817643914167, 1.7389418801951826]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -2.073583354479815, upper: 1.6605728147450785}
- {joint: elbow, quantity: position, lower: -1.3040548084171184, upper: 0.06747082460417625}
solver: {tolerance: 1.0e-06}
