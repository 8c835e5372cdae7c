# corpus task 024-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.306)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.233}
horizon: 2.12
start:
  cart: [-0.2109, 0.0]
  pendulum: [-1.8189, 0.0]
goal:
  cart: [-2.4692827315120858, 1.7680681648226422]
  pendulum: [-1.8032971756210423, 0.24782664406363206]
control: {basis: fourier, harmonics: 4}
solver: {tolerance: 1.0e-06}
