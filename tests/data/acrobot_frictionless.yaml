# example-robot-data double_pendulum as an acrobot with no friction at all and no solver key:
# issue #33 (1000 iterations, not converged, with the defaults of that time).
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
  friction: {joint1: 0.0, joint2: 0.0}
horizon: 3.0
start: {joint1: [pi, 0], joint2: [0, 0]}
goal:  {joint1: [0, 0], joint2: [0, 0]}
control:
  harmonics: 8
