# corpus task 026-rr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, far (passive excursion 0.902)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.297}
horizon: 2.27
start:
  shoulder: [0.4023, 0.0]
  elbow: [-0.6928, 0.0]
goal:
  shoulder: [5.408646176124323, 3.392589566892868]
  elbow: [0.20948882158201768, 0.5697225061999969]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder, quantity: torque, lower: -1.4239828940955266, upper: 2.061507284490453}
solver: {tolerance: 1.0e-06}
