# corpus task 240-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds none, 0 obstacles, near (passive excursion 0.145)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 2.36
start:
  shoulder: [-0.938, 0.0]
  elbow: [1.1603, 0.0]
goal:
  shoulder: [-0.7926853760108645, 0.20393296111561762]
  elbow: [0.5713630113066706, -0.7685304188914093]
control: {basis: fourier, harmonics: 3}
solver: {tolerance: 0.0001}
