# RR-bar of the paper (Sec. 4.2, without friction) with a post in the way: the paper's plan swings
# the upper arm through (0.05, 0.3), where this task puts a post of radius 0.05 (a cylinder along
# the joint axes: a circle in the plane of the motion).  Every link must keep 0.02 m from it.
robot:
  urdf: ../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:  {shoulder: [0, 0], elbow: [-pi/4, 0]}
obstacles:
  - {name: post, shape: cylinder, radius: 0.05, length: 0.2, position: [0.05, 0.3, 0]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -7.5, upper: 7.5}
  - {distance: [all, post], lower: 0.02}
control:
  basis: fourier
  harmonics: 4
  initial: [1, 0, 0, 0, 0, 0, 0, 0, 0]
solver:
  gamma: 0.5
  tolerance: 1.0e-6
  integrator: rk8
  steps: 40
