# corpus task 200-xarm7-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['velocity', 'acceleration'], 0 obstacles, near (passive excursion 0.428)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.85
start:
  joint1: [-0.0143, 0.0]
  joint2: [0.5839, 0.0]
  joint3: [-0.5754, 0.0]
  joint4: [1.1502, 0.0]
  joint5: [0.712, 0.0]
  joint6: [0.8399, 0.0]
  joint7: [-0.3315, 0.0]
goal:
  joint1: [1.5965651410847606, 1.7103516214794603]
  joint2: [1.5129315659918894, 0.9634851994771496]
  joint3: [-1.354758205733062, -1.0030828268171756]
  joint4: [2.229112297426317, 1.443062767162054]
  joint5: [2.8210998690059825, 2.0766869137204442]
  joint6: [1.2667885114639226, -0.01391331480990199]
  joint7: [-1.5064903060959145, -1.4309829976587627]
control: {basis: legendre, degree: 4}
bounds:
- {joint: all, quantity: velocity, lower: -2.154184666166576, upper: 2.154184666166576}
- {joint: joint7, quantity: acceleration, lower: -1.1423637702850593, upper: 0.09611239880170835}
solver: {tolerance: 1.0e-06}
