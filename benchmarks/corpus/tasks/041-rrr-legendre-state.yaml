# corpus task 041-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['urdf_limit', 'acceleration'], 0 obstacles, near (passive excursion 0.115)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.223}
horizon: 1.78
start:
  shoulder: [-0.3857, 0.0]
  elbow: [1.0269, 0.0]
  wrist: [0.0811, 0.0]
goal:
  shoulder: [-0.8977625649893515, -0.4871621193379772]
  elbow: [0.8269396443058127, -0.49282080001549555]
  wrist: [0.19588186233237895, 0.07537605084105299]
control: {basis: legendre, degree: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: acceleration, lower: -0.7032650129025418, upper: 0.004318325010104929}
solver: {tolerance: 1.0e-05}
