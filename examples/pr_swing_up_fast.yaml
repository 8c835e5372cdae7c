# The paper's PR-bar swing-up (Sec. 4.1, eps = 0, |x1| < 0.6) solved the fast way: multiple shooting
# over 4 segments, started on the straight line from start to goal, and 40 rk8 steps.
# 7 iterations and about 10 ms of iterating, against 59 for the paper's single shooting.
robot:
  urdf: ../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0}
horizon: 1.0
start: {cart: [0, 0], pendulum: [-pi/2, 0]}
goal:  {cart: [0, 0], pendulum: [pi/2, 0]}
bounds:
  - {joint: cart, quantity: position, lower: -0.6, upper: 0.6}
control:
  harmonics: 4
solver:
  gamma: 0.15
  integrator: rk8
  steps: 40
  segments: 4
