# corpus task 103-pendubot-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position'], 0 obstacles, far (passive excursion 1.17)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.06}
horizon: 2.16
start:
  joint1: [-0.1408, 0.0]
  joint2: [-0.0467, 0.0]
goal:
  joint1: [-24.692233043627947, -26.997030253058536]
  joint2: [0.1362049689344255, 3.8817754397101756]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: joint1, quantity: position, lower: -28.565653515182092, upper: 3.732620471554144}
solver: {tolerance: 1.0e-06}
