# corpus task 011-rrr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['urdf_limit', 'torque', 'velocity'], 0 obstacles, far (passive excursion 0.816)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
horizon: 2.23
start:
  shoulder: [-0.7108, 0.0]
  elbow: [0.9404, 0.0]
  wrist: [-0.3371, 0.0]
goal:
  shoulder: [-2.442207509214461, -1.2466486739385323]
  elbow: [1.6132948396120814, -0.3054214559682207]
  wrist: [0.41006267742874075, -0.6985868879577839]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: shoulder, quantity: torque, lower: -0.5760189894700816, upper: 0.2143348575281995}
- {joint: all, quantity: velocity, lower: -1.3053951396033712, upper: 1.3053951396033712}
solver: {tolerance: 1.0e-05}
