# A time-optimal PR-bar swing-up (the paper's Sec. 4.1, eps = 0, |x1| < 0.6) under an
# acceleration bound |u| <= 40 m/s^2: the horizon is free in [0.3, 3] s, started at 1 s, the
# Fourier basis scaled with it, and the objective is T itself. The iteration (19) first finds a
# plan - by multiple shooting (segments: 4) at T = 0.86 s; single shooting finds one at 1.78 s
# and then takes 152 iterations instead of 63 - then the SQP among the plans shortens it to
# T = 0.5572 s, where the acceleration bound holds it back. CasADi + IPOPT over the same basis, grid and bound: see
# benchmarks/README.md.
robot:
  urdf: ../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0}
horizon: {min: 0.3, max: 3.0, initial: 1.0}
start: {cart: [0, 0], pendulum: [-pi/2, 0]}
goal:  {cart: [0, 0], pendulum: [pi/2, 0]}
bounds:
  - {joint: cart, quantity: position, lower: -0.6, upper: 0.6}
  - {joint: cart, quantity: acceleration, lower: -40, upper: 40}
control:
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
objective: duration
solver:
  gamma: 0.15
  steps: 300
  segments: 4
