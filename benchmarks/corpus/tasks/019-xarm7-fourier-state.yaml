# corpus task 019-xarm7-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['velocity', 'position'], 0 obstacles, far (passive excursion 0.544)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 2.45
start:
  joint1: [0.8143, 0.0]
  joint2: [-0.9959, 0.0]
  joint3: [0.6114, 0.0]
  joint4: [2.321, 0.0]
  joint5: [0.7212, 0.0]
  joint6: [1.0401, 0.0]
  joint7: [-0.0925, 0.0]
goal:
  joint1: [-2.090069360054834, -1.6352995444035674]
  joint2: [-0.9262249407703996, -0.5688782306124356]
  joint3: [3.1325971474425707, 1.4279775022078764]
  joint4: [4.0602100127281355, 0.5474835202057797]
  joint5: [3.1596045249504168, 2.1350501836270213]
  joint6: [1.5837566805689285, 0.163848289600851]
  joint7: [6.427674403491401, 4.607529253798858]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -4.706126852038635, upper: 4.706126852038635}
- {joint: joint7, quantity: position, lower: -0.35019671795190477, upper: 6.685371121443306}
solver: {tolerance: 1.0e-05}
