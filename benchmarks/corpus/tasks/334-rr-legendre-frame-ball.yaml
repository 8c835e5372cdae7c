# corpus task 334-rr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'position', 'torque', 'clearance'], 1 obstacles, near (passive excursion 0.181)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.238}
horizon: 2.2
start:
  shoulder: [0.4977, 0.0]
  elbow: [0.8587, 0.0]
goal:
  frame: tip
  position: [0.06535989953791424, 0.9308108449802495, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 6}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -1.7675667059564804, upper: 1.0107669795104626}
- {joint: shoulder, quantity: position, lower: 0.42298372189129113, upper: 1.195086100264586}
- {joint: shoulder, quantity: torque, lower: -0.3137680984454363, upper: 0.2790897071349683}
- distance: [all, ball]
  lower: 0.0212
obstacles:
- name: ball
  shape: sphere
  radius: 0.051
  position: [0.07802138678350105, 0.4938751494096249, 0.0]
solver: {tolerance: 1.0e-05}
