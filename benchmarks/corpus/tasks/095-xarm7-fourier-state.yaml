# corpus task 095-xarm7-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['acceleration', 'torque'], 0 obstacles, swing-up (passive excursion 2.445)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 1.91
start:
  joint1: [-0.1048, 0.0]
  joint2: [-0.3906, 0.0]
  joint3: [0.8788, 0.0]
  joint4: [1.3817, 0.0]
  joint5: [-0.4554, 0.0]
  joint6: [0.3753, 0.0]
  joint7: [-0.4356, 0.0]
goal:
  joint1: [0.697665178079777, 0.7236948684721941]
  joint2: [2.053905742385945, 2.8005609324331524]
  joint3: [-1.095246157633459, -2.439534670987058]
  joint4: [4.284508348106372, 4.106859493196742]
  joint5: [-6.4490660061927, -5.769411202108014]
  joint6: [0.31929655422187353, 0.7697326462873696]
  joint7: [-2.406295739079759, -2.128002204360876]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: joint7, quantity: acceleration, lower: -2.039031894056382, upper: 0.41199496207985536}
- {joint: joint3, quantity: torque, lower: -11.72236220514936, upper: 2.4703606556440247}
solver: {tolerance: 1.0e-06}
