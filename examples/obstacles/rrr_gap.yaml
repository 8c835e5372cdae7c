# The planar three-link arm with one motor (examples/rrr_two_passive.yaml: shoulder active, elbow
# and wrist passive with friction) through a gap between two boxes: its plan without them swings
# the last link through the lower box; here every link keeps 0.01 m from both.
robot:
  urdf: ../../urdf/rrr.urdf
  passive: [elbow, wrist]
horizon: 3.0
start: {shoulder: [0, 0], elbow: [pi/4, 0], wrist: [0, 0]}
goal:  {shoulder: [0.5, 0], elbow: [0, 0], wrist: [0.3, 0]}
obstacles:
  - {name: left,  shape: box, size: [0.12, 0.1, 0.2], position: [0.4352, -0.5619, 0], rpy: [0, 0, -1.6505]}
  - {name: right, shape: box, size: [0.12, 0.1, 0.2], position: [0.1760, -0.5412, 0], rpy: [0, 0, -1.6505]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -8, upper: 8}
  - {distance: [all, all], lower: 0.01}
control:
  harmonics: 5
solver:
  integrator: rk8
  steps: 60
  max_iterations: 300
