# corpus task 096-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds none, 0 obstacles, near (passive excursion 0.167)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.148}
horizon: 2.44
start:
  shoulder: [-0.5426, 0.0]
  elbow: [-0.2089, 0.0]
goal:
  shoulder: [-0.42631779117165686, -0.0680434380062045]
  elbow: [-0.5720789485223658, 0.07379129136438667]
control: {basis: bspline, knots: 7}
solver: {tolerance: 0.0001}
