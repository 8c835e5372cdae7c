# corpus task 145-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity'], 0 obstacles, far (passive excursion 1.527)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.052}
horizon: 1.3
start:
  shoulder: [0.1261, 0.0]
  elbow: [-1.2911, 0.0]
goal:
  frame: tip
  position: [-0.42989429585567174, -0.9017967901451616, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: velocity, lower: -18.222475266576613, upper: 18.222475266576613}
solver: {tolerance: 1.0e-05}
