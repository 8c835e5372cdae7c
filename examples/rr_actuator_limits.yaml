# RR-bar of the paper (Sec. 4.2, no friction) with actuator limits and the whole state bounded:
# the shoulder's acceleration |u| < 17 rad/s^2 and torque |tau| < 3.3 N m (the unbounded plan
# needs 4.03 N m, so the torque limit binds), every position within [-3, 3] and every velocity
# within [-8, 8].
robot:
  urdf: ../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:  {shoulder: [0, 0], elbow: [-pi/4, 0]}
bounds:
  - {joint: all, quantity: position, lower: -3, upper: 3}       # one bound per joint
  - {joint: all, quantity: velocity, lower: -8, upper: 8}
  - {joint: shoulder, quantity: acceleration, lower: -17, upper: 17}
  - {joint: shoulder, quantity: torque, lower: -3.3, upper: 3.3}
  # or, from the URDF's <limit effort>:  {joint: shoulder, quantity: torque, urdf_limit: true}
control:
  harmonics: 4
solver:
  gamma: 0.5
