# corpus task 339-pr-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['pendulum'], bounds ['velocity', 'position', 'clearance'], 1 obstacles, near (passive excursion 0.193)
robot:
  urdf: ../../../urdf/pr.urdf
  passive: [pendulum]
  friction: {pendulum: 0.216}
horizon: 1.93
start:
  cart: [-0.1702, 0.0]
  pendulum: [-1.3347, 0.0]
goal:
  cart: [-0.16728547206102076, -0.00575546675328331]
  pendulum: [-1.5279974452876715, -0.0030446911793950648]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -0.230868765744968, upper: 0.230868765744968}
- {joint: cart, quantity: position, lower: -0.2339163287750024, upper: -0.16133801192741937}
- distance: [all, ball]
  lower: 0.7494
obstacles:
- name: ball
  shape: sphere
  radius: 0.056
  position: [1.0814256880422513, 0.0, -0.09997602509602216]
solver: {tolerance: 1.0e-06}
