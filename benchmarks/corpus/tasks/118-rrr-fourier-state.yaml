# corpus task 118-rrr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['velocity', 'urdf_limit'], 0 obstacles, far (passive excursion 1.151)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
horizon: 2.97
start:
  shoulder: [0.6121, 0.0]
  elbow: [1.1202, 0.0]
  wrist: [0.2162, 0.0]
goal:
  shoulder: [2.995147783748486, 1.476683866212145]
  elbow: [-2.8004237221073387, -2.839158117454695]
  wrist: [1.3674685014038497, 2.1186201845154167]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: velocity, lower: -3.5503147798226666, upper: 3.5503147798226666}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
