# corpus task 100-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'position'], 0 obstacles, far (passive excursion 0.656)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.185}
horizon: 2.85
start:
  shoulder: [0.6224, 0.0]
  elbow: [-0.5962, 0.0]
goal:
  shoulder: [18.314432872072008, 14.004024166032467]
  elbow: [-0.07572131100869117, 0.04961012722257448]
control: {basis: legendre, degree: 3}
bounds:
- {joint: shoulder, quantity: acceleration, lower: 1.7525053478923398, upper: 9.627783809900505}
- {joint: shoulder, quantity: position, lower: -3.796283778647065, upper: 22.733116650719072}
solver: {tolerance: 0.0001}
