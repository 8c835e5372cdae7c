# corpus task 293-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position'], 0 obstacles, swing-up (passive excursion 2.718)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.04}
horizon: 3.34
start:
  joint1: [-0.117, 0.0]
  joint2: [0.1702, 0.0]
goal:
  joint1: [3.4542384457937314, 0.042477018895972954]
  joint2: [-0.2362027323480333, -0.3196025024517144]
control: {basis: legendre, degree: 3}
bounds:
- {joint: joint1, quantity: position, lower: -0.4945237808891059, upper: 3.8317622266828373}
solver: {tolerance: 0.0001}
