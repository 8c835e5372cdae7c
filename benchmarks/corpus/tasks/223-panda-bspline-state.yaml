# corpus task 223-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['urdf_limit', 'torque'], 0 obstacles, near (passive excursion 0.364)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.154}
horizon: 1.96
start:
  panda_joint1: [0.0566, 0.0]
  panda_joint2: [0.8781, 0.0]
  panda_joint3: [0.0315, 0.0]
  panda_joint4: [-1.6608, 0.0]
  panda_joint5: [1.5952, 0.0]
  panda_joint6: [1.011, 0.0]
  panda_joint7: [1.5887, 0.0]
  panda_finger_joint1: [0.0192, 0.0]
  panda_finger_joint2: [0.0155, 0.0]
goal:
  panda_joint1: [-0.22633730740221678, -0.24226523999015212]
  panda_joint2: [1.194940241771426, 0.3305544105731366]
  panda_joint3: [-0.20286350738859257, -0.14713274593808154]
  panda_joint4: [-1.2416248057140529, 0.26740008174845464]
  panda_joint5: [1.7093900005575635, 0.10582472810980527]
  panda_joint6: [0.9796458835590562, -0.045458826937205675]
  panda_joint7: [1.224867328686226, -0.19762775031355567]
  panda_finger_joint1: [0.026050236345209615, 0.004042891343296416]
  panda_finger_joint2: [0.015452724540975345, -0.0002866228958075395]
control: {basis: bspline, knots: 7}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: panda_finger_joint2, quantity: torque, lower: -0.019206551073785827, upper: 0.04525543011509174}
solver: {tolerance: 0.0001}
