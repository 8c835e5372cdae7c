# The paper's PR-bar swing-up (Sec. 4.1, eps = 0, |x1| < 0.6) with the least control effort:
# once a plan is found, the integral of u^2 descends among the plans (uaplan/optimality.py)
# until its relative projected gradient is below 1e-6. The first plan found uses 66.6; this one
# about 50.26, the local optimum CasADi + IPOPT finds over the same Fourier basis (50.3).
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
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
objective: control_effort
solver:
  gamma: 0.15
  tolerance: 1.0e-6
  max_iterations: 1000
  steps: 1000
  beta: 100
