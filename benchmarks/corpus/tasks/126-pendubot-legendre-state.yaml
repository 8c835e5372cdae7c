# corpus task 126-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 3.821)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.016}
horizon: 3.53
start:
  joint1: [0.0777, 0.0]
  joint2: [0.2635, 0.0]
goal:
  joint1: [1.5633590408541245, 1.4023562405522987]
  joint2: [1.6273701963945784, -1.3591681483574063]
control: {basis: legendre, degree: 4}
bounds:
- {joint: joint1, quantity: acceleration, lower: -0.8317115871406486, upper: 0.890110711705149}
solver: {tolerance: 1.0e-06}
