# corpus task 270-rr-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.24)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.211}
horizon: 1.65
start:
  shoulder: [0.7289, 0.0]
  elbow: [-0.5897, 0.0]
goal:
  frame: tip
  position: [-0.8003407543051951, 0.5987169307076534, 0.0]
  axes: [x, y]
control: {basis: bspline, knots: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
