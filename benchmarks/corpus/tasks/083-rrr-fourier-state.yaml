# corpus task 083-rrr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['position', 'urdf_limit'], 0 obstacles, far (passive excursion 1.269)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.077}
horizon: 2.47
start:
  shoulder: [0.3936, 0.0]
  elbow: [0.7427, 0.0]
  wrist: [-0.2768, 0.0]
goal:
  shoulder: [-9.257775412689064, -9.157183190104915]
  elbow: [-0.5265239767681054, -2.1796423350951786]
  wrist: [-8.668386475562965, -7.054806931178353]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: elbow, quantity: position, lower: -0.5846865879232591, upper: 1.950796071202333}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
