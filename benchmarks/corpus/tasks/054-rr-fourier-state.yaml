# corpus task 054-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'torque'], 0 obstacles, far (passive excursion 1.707)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.167}
horizon: 2.8
start:
  shoulder: [0.9016, 0.0]
  elbow: [-0.8892, 0.0]
goal:
  shoulder: [-6.658718895993668, -3.8887948472367286]
  elbow: [0.26383133646985507, -0.5714682045542054]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -8.707694689344532, upper: 4.439816771657932}
- {joint: shoulder, quantity: torque, lower: -2.8253815743037842, upper: 2.6407049850717987}
solver: {tolerance: 1.0e-05}
