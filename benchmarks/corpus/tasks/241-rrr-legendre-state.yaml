# corpus task 241-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['velocity', 'torque'], 0 obstacles, far (passive excursion 1.792)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.277, wrist: 0.24}
horizon: 2.5
start:
  shoulder: [-0.4292, 0.0]
  elbow: [0.9014, 0.0]
  wrist: [-1.1187, 0.0]
goal:
  shoulder: [14.131193181540555, 13.291574322786644]
  elbow: [-0.09536985993390586, -0.3529039695865011]
  wrist: [-0.02047383341613032, -0.11995213998427762]
control: {basis: legendre, degree: 6}
bounds:
- {joint: all, quantity: velocity, lower: -15.142390426343255, upper: 15.142390426343255}
- {joint: shoulder, quantity: torque, lower: -3.130072986380385, upper: 12.329807091032162}
solver: {tolerance: 0.0001}
