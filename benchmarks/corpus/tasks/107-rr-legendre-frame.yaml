# corpus task 107-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'position'], 0 obstacles, swing-up (passive excursion 2.618)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.71
start:
  shoulder: [0.153, 0.0]
  elbow: [-0.2333, 0.0]
goal:
  frame: tip
  position: [-0.9557332697205361, 0.2887013232005714, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 4}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -10.797615362268186, upper: -2.448366295070329}
- {joint: shoulder, quantity: position, lower: -9.943758765838867, upper: 0.43544689575503603}
solver: {tolerance: 1.0e-05}
