# corpus task 311-pr-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'urdf_limit'], 0 obstacles, far (passive excursion 0.936)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.07
start:
  cart: [-0.239, 0.0]
  pendulum: [-1.4574, 0.0]
goal:
  frame: tip
  position: [-4.081815366231053, 0.0, -0.1990941413103535]
  axes: [x, z]
control: {basis: legendre, degree: 3}
bounds:
- {joint: all, quantity: velocity, lower: -6.81906022563497, upper: 6.81906022563497}
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
