# corpus task 140-xarm7-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['position'], 0 obstacles, far (passive excursion 0.673)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 2.88
start:
  joint1: [-0.5973, 0.0]
  joint2: [1.0656, 0.0]
  joint3: [-0.5947, 0.0]
  joint4: [2.6278, 0.0]
  joint5: [0.8318, 0.0]
  joint6: [0.9435, 0.0]
  joint7: [0.3618, 0.0]
goal:
  joint1: [0.08171383778947867, 0.39312188631742906]
  joint2: [0.7327454168418277, -0.22461794939395252]
  joint3: [0.557746165132899, 0.8170741176589663]
  joint4: [1.0719513894999557, -1.0064964460027686]
  joint5: [1.5451075808182981, 0.3185056765174401]
  joint6: [1.4007733586777695, -0.3348499791189111]
  joint7: [-0.3689664672856562, -0.5276393811497133]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint1, quantity: position, lower: -0.6989135268609592, upper: 0.18332736465043775}
solver: {tolerance: 1.0e-06}
