# corpus task 197-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds none, 0 obstacles, far (passive excursion 1.979)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.28, wrist: 0.007}
horizon: 1.55
start:
  shoulder: [-0.255, 0.0]
  elbow: [-0.9591, 0.0]
  wrist: [-0.4907, 0.0]
goal:
  shoulder: [-7.013163854859456, -8.796834049897633]
  elbow: [0.10945071372209804, 1.0577092078272163]
  wrist: [-0.02855467003053512, 1.9197759287618332]
control: {basis: legendre, degree: 3}
solver: {tolerance: 1.0e-06}
