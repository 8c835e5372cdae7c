# corpus task 165-rr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'urdf_limit', 'torque'], 0 obstacles, far (passive excursion 1.759)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
horizon: 2.34
start:
  shoulder: [0.3776, 0.0]
  elbow: [-0.3043, 0.0]
goal:
  frame: tip
  position: [0.4315455354138693, 0.2779581460383738, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 5}
bounds:
- {joint: shoulder, quantity: acceleration, lower: 0.003991098101759405, upper: 1.9194984383519005}
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: torque, lower: 0.01174932560706328, upper: 0.29372967352653767}
solver: {tolerance: 1.0e-06}
