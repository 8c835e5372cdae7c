# The paper's PR-bar swing-up with pendulum friction (Sec. 4.1, eps = 0.02, |x1| < 0.6) with the
# least control effort. beta: 200 instead of the paper's 100: the least effort passes 0.041 m
# from the cart bound, and at beta = 100 the smooth penalty (10) keeps the plan 0.068 m from it,
# which costs 1% (189.05 instead of 187.15); at 200 uaplan reaches IPOPT's local optimum over the
# same Fourier basis to 7 digits (benchmarks/README.md).
robot:
  urdf: ../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.02}
horizon: 1.0
start: {cart: [0, 0], pendulum: [-pi/2, 0]}
goal:  {cart: [0, 0], pendulum: [pi/2, 0]}
bounds:
  - {joint: cart, quantity: position, lower: -0.6, upper: 0.6}
control:
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
objective: control_effort
solver:
  gamma: 0.15
  tolerance: 1.0e-6
  max_iterations: 1000
  steps: 1000
  beta: 200
