# corpus task 195-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.935)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.072}
horizon: 2.04
start:
  shoulder: [0.88, 0.0]
  elbow: [0.9786, 0.0]
goal:
  shoulder: [3.54706796564431, 3.1260879106420743]
  elbow: [-0.9269451521661773, 0.6526890520023535]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
