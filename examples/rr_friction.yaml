# RR-bar (planar double pendulum, no gravity) of the paper, Sec. 4.2, with friction on the elbow (eps = 0.15).
# The shoulder velocity must stay within |x2| < 7.5 rad/s.
robot:
  urdf: ../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.15}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:  {shoulder: [0, 0], elbow: [-pi/4, 0]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -7.5, upper: 7.5}
control:
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
solver:
  gamma: 0.5
  tolerance: 1.0e-6
  max_iterations: 1000
  steps: 1000
  beta: 100
