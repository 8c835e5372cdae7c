# corpus task 208-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity'], 0 obstacles, far (passive excursion 0.611)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.12
start:
  cart: [0.2171, 0.0]
  pendulum: [-1.6881, 0.0]
goal:
  cart: [0.05317768851698085, -0.00785780828314549]
  pendulum: [-1.7168773207851824, 5.4717941889855926]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -5.732872241928493, upper: 5.732872241928493}
solver: {tolerance: 1.0e-05}
