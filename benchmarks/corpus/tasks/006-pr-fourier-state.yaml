# corpus task 006-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.468)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.41
start:
  cart: [0.0528, 0.0]
  pendulum: [-1.7643, 0.0]
goal:
  cart: [1.4351900794587158, 1.9207578136964996]
  pendulum: [-1.3074416234334245, -0.6861033099684736]
control: {basis: fourier, harmonics: 3}
solver: {tolerance: 1.0e-06}
