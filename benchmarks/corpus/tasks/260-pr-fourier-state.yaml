# corpus task 260-pr-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['position'], 0 obstacles, near (passive excursion 0.256)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.245}
horizon: 2.15
start:
  cart: [0.08, 0.0]
  pendulum: [-1.3464, 0.0]
goal:
  cart: [0.44951759212395814, 1.099570988741184]
  pendulum: [-1.602279371257818, -0.08672030072616632]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: cart, quantity: position, lower: 0.05852276334191839, upper: 0.47099482878203974}
solver: {tolerance: 1.0e-06}
