# PR-bar (cart-pole) swing-up of the paper, Sec. 4.1, with friction on the pendulum (eps = 0.02).
# The cart must stay within |x1| < 0.6 m.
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
solver:
  gamma: 0.15
  tolerance: 1.0e-6
  max_iterations: 1000
  steps: 1000
  beta: 100
