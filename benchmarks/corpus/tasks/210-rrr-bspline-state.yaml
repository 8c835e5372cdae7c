# corpus task 210-rrr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, near (passive excursion 0.233)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
  friction: {elbow: 0.275}
horizon: 2.35
start:
  shoulder: [-0.8398, 0.0]
  elbow: [1.0745, 0.0]
  wrist: [-0.3982, 0.0]
goal:
  shoulder: [-1.629018724365493, -0.3069760805367007]
  elbow: [1.2088755694037836, -0.13844978127418137]
  wrist: [-1.3109075627941167, -0.4987293001111738]
control: {basis: bspline, knots: 6}
bounds:
- {joint: wrist, quantity: torque, lower: -0.024442304505870868, upper: 0.0016156743597723158}
solver: {tolerance: 0.0001}
