# corpus task 085-pr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds none, 0 obstacles, near (passive excursion 0.101)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.236}
horizon: 1.59
start:
  cart: [0.0906, 0.0]
  pendulum: [-1.3238, 0.0]
goal:
  cart: [-4.58305959795671, -6.047528246649478]
  pendulum: [-1.2299924436962593, 0.14380021605845222]
control: {basis: legendre, degree: 5}
solver: {tolerance: 1.0e-05}
