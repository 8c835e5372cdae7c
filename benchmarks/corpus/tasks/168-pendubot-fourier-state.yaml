# corpus task 168-pendubot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds none, 0 obstacles, far (passive excursion 1.77)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 3.69
start:
  joint1: [-0.0792, 0.0]
  joint2: [-0.1401, 0.0]
goal:
  joint1: [-44.97367406114389, -23.733564065021728]
  joint2: [0.3651446444946955, -2.083130473692951]
control: {basis: fourier, harmonics: 5}
solver: {tolerance: 1.0e-06}
