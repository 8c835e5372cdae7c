# rr_actuator_limits.yaml with the least torque effort, the integral of tau^T tau of the feedback
# law (3): 5.12 for the first plan found, about 2.38 here, and the shoulder's peak torque falls
# from 3.20 to 2.19 N m (its bound is 3.3).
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
objective: torque_effort
solver:
  gamma: 0.5
