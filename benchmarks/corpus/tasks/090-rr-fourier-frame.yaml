# corpus task 090-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit', 'position'], 0 obstacles, near (passive excursion 0.037)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
horizon: 1.57
start:
  shoulder: [-0.6722, 0.0]
  elbow: [-0.7477, 0.0]
goal:
  frame: tip
  position: [0.5027465004026254, -0.8091939200308833, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: elbow, quantity: position, lower: -0.7745037655897886, upper: -0.5992615800215084}
solver: {tolerance: 1.0e-06}
