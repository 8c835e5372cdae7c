# corpus task 326-pr-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'acceleration', 'clearance'], 1 obstacles, near (passive excursion 0.079)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.231}
horizon: 2.27
start:
  cart: [0.2037, 0.0]
  pendulum: [-1.5099, 0.0]
goal:
  frame: tip
  position: [1.1275689078008397, 0.0, -0.1999992221415457]
  axes: [x, z]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -0.7267308933454018, upper: 0.7267308933454018}
- {joint: cart, quantity: acceleration, lower: -0.3940418020328468, upper: 0.9238390604732793}
- distance: [all, ball]
  lower: 0.12
obstacles:
- name: ball
  shape: sphere
  radius: 0.066
  position: [1.6218990743226733, 0.0, -0.0997997224978982]
solver: {tolerance: 0.0001}
