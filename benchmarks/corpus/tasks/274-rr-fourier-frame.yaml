# corpus task 274-rr-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration'], 0 obstacles, far (passive excursion 1.082)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 1.26
start:
  shoulder: [-0.4645, 0.0]
  elbow: [0.826, 0.0]
goal:
  frame: tip
  position: [0.545808159285548, -0.19207864105495548, 0.0]
  axes: [x, y]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -2.5547576516682318, upper: 0.17437809586454894}
solver: {tolerance: 1.0e-05}
