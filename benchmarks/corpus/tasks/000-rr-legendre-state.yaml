# corpus task 000-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, far (passive excursion 0.824)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.237}
horizon: 1.74
start:
  shoulder: [0.8103, 0.0]
  elbow: [-0.9679, 0.0]
goal:
  shoulder: [-1.254285274899978, -1.3891371562835435]
  elbow: [-0.1738470995249281, -0.3235924717633302]
control: {basis: legendre, degree: 4}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.6393042842515818, upper: 0.5105072732893406}
solver: {tolerance: 0.0001}
