# corpus task 113-rrr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['acceleration', 'velocity', 'position'], 0 obstacles, near (passive excursion 0.183)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
  friction: {wrist: 0.248}
horizon: 2.65
start:
  shoulder: [-0.2067, 0.0]
  elbow: [-0.3852, 0.0]
  wrist: [0.345, 0.0]
goal:
  shoulder: [2.528063685916475, 1.6125729710798569]
  elbow: [-2.7322974609124135, -2.55316215706241]
  wrist: [0.4838893870305004, 0.1433327927220017]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -0.6435439818821088, upper: 2.286692267199161}
- {joint: all, quantity: velocity, lower: -3.1598756886956743, upper: 3.1598756886956743}
- {joint: wrist, quantity: position, lower: 0.10991732454397929, upper: 0.5361462215755135}
solver: {tolerance: 1.0e-06}
