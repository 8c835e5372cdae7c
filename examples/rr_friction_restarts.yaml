# RR-bar with elbow friction (eps = 0.15) and a shoulder velocity bound of |x2| < 3.5 rad/s,
# half the paper's. From the default lambda0 the iteration stalls; run it with restarts:
#   uaplan solve examples/rr_friction_restarts.yaml --restarts 4
# The second (seeded) initial guess converges.
robot:
  urdf: ../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.15}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:  {shoulder: [0, 0], elbow: [-pi/4, 0]}
bounds:
  - {joint: shoulder, quantity: velocity, lower: -3.5, upper: 3.5}
control:
  harmonics: 4           # control.initial omitted: lambda0 = (1, 0, ..., 0)
solver:
  integrator: rk8
  steps: 40
