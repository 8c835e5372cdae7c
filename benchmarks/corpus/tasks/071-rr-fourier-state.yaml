# corpus task 071-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity', 'torque'], 0 obstacles, near (passive excursion 0.111)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.253}
horizon: 1.41
start:
  shoulder: [0.4093, 0.0]
  elbow: [-1.086, 0.0]
goal:
  shoulder: [0.5206142231540535, 0.06006751879411543]
  elbow: [-1.9585365561725059, -2.2367150739579142]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: all, quantity: velocity, lower: -2.525456768763911, upper: 2.525456768763911}
- {joint: elbow, quantity: torque, lower: -0.2038718367810982, upper: 0.06650798623720795}
solver: {tolerance: 1.0e-06}
