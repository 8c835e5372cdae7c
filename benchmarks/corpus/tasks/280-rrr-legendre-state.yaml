# corpus task 280-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['urdf_limit', 'position'], 0 obstacles, far (passive excursion 1.43)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.056, wrist: 0.194}
horizon: 1.85
start:
  shoulder: [-0.157, 0.0]
  elbow: [0.5729, 0.0]
  wrist: [-1.0686, 0.0]
goal:
  shoulder: [-5.187243276916609, -6.476498334714911]
  elbow: [-0.5398663475526932, -2.6203873647645755]
  wrist: [-0.06125350574060699, -0.4456497192798213]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: wrist, quantity: position, lower: -1.1007267888537704, upper: 0.04028826623573752}
solver: {tolerance: 1.0e-05}
