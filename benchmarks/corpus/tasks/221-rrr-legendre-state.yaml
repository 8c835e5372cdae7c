# corpus task 221-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['acceleration', 'urdf_limit'], 0 obstacles, far (passive excursion 0.553)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.053}
horizon: 2.84
start:
  shoulder: [-0.3621, 0.0]
  elbow: [0.1, 0.0]
  wrist: [0.4892, 0.0]
goal:
  shoulder: [-2.8501627860101353, -1.1956698486615698]
  elbow: [-2.575952257576134, -1.8970743254577425]
  wrist: [0.317519595156766, -0.2369793877288332]
control: {basis: legendre, degree: 4}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -0.9218931022389963, upper: 0.4035409504023657}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
