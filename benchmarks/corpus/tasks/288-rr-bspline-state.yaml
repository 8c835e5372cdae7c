# corpus task 288-rr-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque', 'position', 'acceleration'], 0 obstacles, near (passive excursion 0.198)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.121}
horizon: 1.39
start:
  shoulder: [-0.9368, 0.0]
  elbow: [1.2153, 0.0]
goal:
  shoulder: [-1.6977930004026824, -0.6993563021832433]
  elbow: [1.3816262776159882, -0.16227382920417974]
control: {basis: bspline, knots: 7}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.6770144766315805, upper: 0.02194184132456528}
- {joint: elbow, quantity: position, lower: 1.2007965927502562, upper: 1.4282550409489423}
- {joint: shoulder, quantity: acceleration, lower: -3.3908201517062273, upper: 0.21571697911295404}
solver: {tolerance: 1.0e-05}
