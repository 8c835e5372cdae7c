# corpus task 313-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 3.723)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.017}
horizon: 2.92
start:
  joint1: [-0.0539, 0.0]
  joint2: [0.261, 0.0]
goal:
  joint1: [-0.498579430554717, -0.9386509050062652]
  joint2: [3.5989451787925795, 0.9879376155172667]
control: {basis: legendre, degree: 7}
bounds:
- {joint: all, quantity: velocity, lower: -11.8415297535325, upper: 11.8415297535325}
solver: {tolerance: 0.0001}
