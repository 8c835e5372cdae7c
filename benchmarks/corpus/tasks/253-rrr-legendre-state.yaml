# corpus task 253-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque', 'position'], 0 obstacles, far (passive excursion 1.419)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.81
start:
  shoulder: [0.134, 0.0]
  elbow: [0.9858, 0.0]
  wrist: [-0.8892, 0.0]
goal:
  shoulder: [-3.3122155238441375, -2.6428824380999427]
  elbow: [-0.43275466607299745, -0.5433975151290455]
  wrist: [-3.5291443271749654, -1.8443636608737495]
control: {basis: legendre, degree: 6}
bounds:
- {joint: wrist, quantity: torque, lower: -0.3629361927165672, upper: 0.127603678029082}
- {joint: wrist, quantity: position, lower: -3.594878652087906, upper: -0.8234656750870594}
solver: {tolerance: 1.0e-06}
