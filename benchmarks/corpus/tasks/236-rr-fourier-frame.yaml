# corpus task 236-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['velocity'], 0 obstacles, near (passive excursion 0.084)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.16}
horizon: 2.68
start:
  shoulder: [0.4754, 0.0]
  elbow: [-1.2404, 0.0]
goal:
  frame: tip
  position: [-0.030925858043644894, 0.277622081615977, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -1.7989724102314675, upper: 1.7989724102314675}
solver: {tolerance: 1.0e-06}
