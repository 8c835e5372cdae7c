# corpus task 030-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.221)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.291}
horizon: 1.63
start:
  cart: [0.0987, 0.0]
  pendulum: [-1.7376, 0.0]
goal:
  cart: [-1.560876735144873, 1.5793202093900953]
  pendulum: [-1.7751599247996053, 0.1316402289018216]
control: {basis: fourier, harmonics: 5}
solver: {tolerance: 1.0e-06}
