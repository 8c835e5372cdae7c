# corpus task 122-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, swing-up (passive excursion 2.65)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.15
start:
  joint1: [-0.1854, 0.0]
  joint2: [-0.1725, 0.0]
goal:
  joint1: [-1.3749668257994025, -0.057528048269744614]
  joint2: [-1.784054973427862, 0.11440895081957565]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint1, quantity: torque, lower: -0.04229856379082363, upper: 0.5685059340929094}
solver: {tolerance: 0.0001}
