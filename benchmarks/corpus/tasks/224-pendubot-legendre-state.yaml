# corpus task 224-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds none, 0 obstacles, swing-up (passive excursion 7.461)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 2.34
start:
  joint1: [-0.0159, 0.0]
  joint2: [0.2611, 0.0]
goal:
  joint1: [-18.145995716540394, -15.281133359388976]
  joint2: [6.589748867199567, 5.069677048550295]
control: {basis: legendre, degree: 4}
solver: {tolerance: 1.0e-06}
