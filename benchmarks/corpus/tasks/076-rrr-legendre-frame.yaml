# corpus task 076-rrr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds none, 0 obstacles, far (passive excursion 1.082)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.078}
horizon: 1.72
start:
  shoulder: [0.4361, 0.0]
  elbow: [-0.4569, 0.0]
  wrist: [0.1055, 0.0]
goal:
  frame: link3
  position: [-0.04639772594568334, 0.4375058783944834, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-06}
