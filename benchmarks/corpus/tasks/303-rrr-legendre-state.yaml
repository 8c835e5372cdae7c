# corpus task 303-rrr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow', 'wrist'], bounds ['acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 2.021)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow, wrist]
  friction: {elbow: 0.185, wrist: 0.226}
horizon: 2.75
start:
  shoulder: [-0.3472, 0.0]
  elbow: [-0.704, 0.0]
  wrist: [0.4504, 0.0]
goal:
  shoulder: [-14.979074656694337, -10.573950117165902]
  elbow: [0.29980997832761214, 0.5384508946697565]
  wrist: [0.057489456806331884, 0.1698220390075687]
control: {basis: legendre, degree: 3}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -7.320428279521021, upper: 2.5237485442179537}
- {joint: shoulder, quantity: torque, lower: -15.026738178378366, upper: 8.815807316999415}
solver: {tolerance: 1.0e-06}
