# A planar three-link arm (urdf/rrr.urdf, horizontal plane) with ONE actuator: the shoulder drives,
# the elbow and the wrist are passive with the URDF's viscous friction (0.05 and 0.02 N m s/rad).
# Both passive joints are steered through the inertial coupling alone, from rest to rest.
robot:
  urdf: ../urdf/rrr.urdf
  passive: [elbow, wrist]
horizon: 3.0
start: {shoulder: [0, 0], elbow: [pi/4, 0], wrist: [0, 0]}
goal:  {shoulder: [0.5, 0], elbow: [0, 0], wrist: [0.3, 0]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -8, upper: 8}
control:
  harmonics: 5
solver:
  integrator: rk8
  steps: 150
