# corpus task 287-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['acceleration', 'velocity'], 0 obstacles, near (passive excursion 0.07)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.028}
horizon: 1.26
start:
  shoulder: [-0.778, 0.0]
  elbow: [-1.379, 0.0]
goal:
  frame: tip
  position: [-0.03804050326308556, -0.5995382681717838, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: elbow, quantity: acceleration, lower: -1.0332751082262834, upper: 0.3004569775272917}
- {joint: all, quantity: velocity, lower: -0.7352966720510795, upper: 0.7352966720510795}
solver: {tolerance: 1.0e-06}
