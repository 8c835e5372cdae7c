# corpus task 300-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds none, 0 obstacles, swing-up (passive excursion 2.161)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 2.33
start:
  shoulder: [0.1369, 0.0]
  elbow: [-0.071, 0.0]
goal:
  shoulder: [-0.866167070613586, 0.1659697366191579]
  elbow: [2.0904597906557942, 0.5635217641734269]
control: {basis: fourier, harmonics: 3}
solver: {tolerance: 1.0e-05}
