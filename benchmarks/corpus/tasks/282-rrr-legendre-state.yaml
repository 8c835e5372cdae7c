# corpus task 282-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds none, 0 obstacles, far (passive excursion 1.239)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.289, wrist: 0.132}
horizon: 2.63
start:
  shoulder: [-0.7109, 0.0]
  elbow: [-0.6901, 0.0]
  wrist: [-1.1261, 0.0]
goal:
  shoulder: [13.122914117962203, 4.546637343730025]
  elbow: [0.126751507793382, 0.4754026156610007]
  wrist: [-0.01204394604435343, 0.12318130741128254]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-06}
