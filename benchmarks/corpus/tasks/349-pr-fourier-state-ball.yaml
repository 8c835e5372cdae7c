# corpus task 349-pr-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['urdf_limit', 'torque', 'clearance'], 1 obstacles, far (passive excursion 0.899)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
horizon: 1.85
start:
  cart: [0.0077, 0.0]
  pendulum: [-1.7698, 0.0]
goal:
  cart: [-2.103883086848037, -2.2209460335129005]
  pendulum: [-1.9069730144599941, 0.15092872392054207]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: cart, quantity: torque, lower: -10.189152993622887, upper: 6.299650627183806}
- distance: [all, ball]
  lower: 0.1694
obstacles:
- name: ball
  shape: sphere
  radius: 0.07
  position: [0.5221304139023015, 0.0, -0.1977268877781828]
solver: {tolerance: 1.0e-06}
