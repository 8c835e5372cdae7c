# corpus task 154-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint2', 'panda_joint6'], bounds ['position'], 0 obstacles, swing-up (passive excursion 4.118)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint2, panda_joint6]
  friction: {panda_joint2: 0.281, panda_joint6: 0.139}
horizon: 1.81
start:
  panda_joint1: [-1.5407, 0.0]
  panda_joint2: [0.2847, 0.0]
  panda_joint3: [-1.3595, 0.0]
  panda_joint4: [-1.9567, 0.0]
  panda_joint5: [-1.6511, 0.0]
  panda_joint6: [1.3587, 0.0]
  panda_joint7: [-1.4655, 0.0]
  panda_finger_joint1: [0.0284, 0.0]
  panda_finger_joint2: [0.0186, 0.0]
goal:
  panda_joint1: [0.29726654725601437, 2.283508968377495]
  panda_joint2: [1.6122950929261848, -1.9147418178191549]
  panda_joint3: [-0.9819498183160312, 0.4497640268115576]
  panda_joint4: [0.5405516117641764, 2.6291786991109736]
  panda_joint5: [2.51932148699401, 4.7646365459329845]
  panda_joint6: [2.631420928933907, -3.3897152577743834]
  panda_joint7: [-3.489020662862533, -0.6524905127771957]
  panda_finger_joint1: [0.05474254985094575, 0.02188854796836675]
  panda_finger_joint2: [0.020877760915660508, 0.012080570393257339]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: panda_joint1, quantity: position, lower: -2.074482920089404, upper: 0.8310494673454183}
solver: {tolerance: 1.0e-06}
