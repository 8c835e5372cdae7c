# corpus task 250-pendubot-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['acceleration'], 0 obstacles, far (passive excursion 0.992)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.095}
horizon: 2.02
start:
  joint1: [0.2656, 0.0]
  joint2: [-0.0755, 0.0]
goal:
  frame: link2
  position: [0.0290872, -0.2961565318962418, -0.0015302142077675308]
  axes: [y, z]
  point: [0.0, 0.0, 0.2]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint1, quantity: acceleration, lower: 2.285375627968839, upper: 11.25692308418943}
solver: {tolerance: 1.0e-05}
