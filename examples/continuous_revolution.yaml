# example-robot-data's double_pendulum_continuous (continuous joints: Pinocchio stores cos, sin),
# elbow passive: a full revolution of the driven shoulder, upright to upright, 0 -> 2 pi in 3 s.
# Positions of continuous joints are unwrapped angles, so 2 pi is a different goal from 0.
robot:
  urdf: example-robot-data:double_pendulum_continuous
  passive: [joint2]
horizon: 3.0
start: {joint1: [0, 0], joint2: [0, 0]}
goal:  {joint1: [2*pi, 0], joint2: [0, 0]}
control:
  harmonics: 6
solver:
  integrator: rk8
  steps: 300
