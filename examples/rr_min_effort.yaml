# The paper's RR-bar task (Sec. 4.2, eps = 0, |x2| < 7.5) with the least control effort: the
# first plan found uses 151.6, this one about 74.54 (CasADi + IPOPT over the same basis: 74.5).
robot:
  urdf: ../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:  {shoulder: [0, 0], elbow: [-pi/4, 0]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -7.5, upper: 7.5}
control:
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
objective: control_effort
solver:
  gamma: 0.5
  tolerance: 1.0e-6
  max_iterations: 1000
  steps: 1000
  beta: 100
