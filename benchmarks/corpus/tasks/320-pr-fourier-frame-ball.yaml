# corpus task 320-pr-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['torque', 'clearance'], 1 obstacles, near (passive excursion 0.306)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.135}
horizon: 1.12
start:
  cart: [0.1233, 0.0]
  pendulum: [-1.6921, 0.0]
goal:
  frame: tip
  position: [-1.8775829824922852, 0.0, -0.1986949884253772]
  axes: [x, z]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: cart, quantity: torque, lower: -21.16663386037325, upper: 7.349528575071021}
- distance: [all, ball]
  lower: 0.1055
obstacles:
- name: ball
  shape: sphere
  radius: 0.075
  position: [0.5893752247861623, 0.0, -0.09943626591375111]
solver: {tolerance: 1.0e-05}
