# corpus task 182-pendubot-legendre-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['torque'], 0 obstacles, far (passive excursion 0.624)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.081}
horizon: 3.64
start:
  joint1: [-0.1041, 0.0]
  joint2: [-0.0279, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.26768638587981686, -0.10041442503583484]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: legendre, degree: 7}
bounds:
- {joint: joint1, quantity: torque, lower: 0.009268414392148927, upper: 2.0286873297209116}
solver: {tolerance: 1.0e-06}
