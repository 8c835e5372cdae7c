# corpus task 157-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['position', 'torque'], 0 obstacles, far (passive excursion 1.906)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.5
start:
  shoulder: [0.8542, 0.0]
  elbow: [-0.486, 0.0]
  wrist: [-0.5743, 0.0]
goal:
  shoulder: [2.9252709757525643, 3.0327422131242003]
  elbow: [-0.7871784829991023, 2.567968526008261]
  wrist: [10.868224817052594, 10.844615438498868]
control: {basis: legendre, degree: 3}
bounds:
- {joint: wrist, quantity: position, lower: -1.3199206369027068, upper: 11.613845453955301}
- {joint: shoulder, quantity: torque, lower: -1.3309757123078247, upper: 4.33332749363173}
solver: {tolerance: 1.0e-06}
