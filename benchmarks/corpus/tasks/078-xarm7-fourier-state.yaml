# corpus task 078-xarm7-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2', 'joint6'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 2.502)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint2, joint6]
horizon: 2.69
start:
  joint1: [0.0795, 0.0]
  joint2: [0.8612, 0.0]
  joint3: [0.9032, 0.0]
  joint4: [1.87, 0.0]
  joint5: [0.3576, 0.0]
  joint6: [-0.3418, 0.0]
  joint7: [0.3203, 0.0]
goal:
  joint1: [1.3169583475505027, 1.0303450457002223]
  joint2: [2.981434286514187, 0.6241841120553979]
  joint3: [-3.4262277459685557, -3.1307206224175785]
  joint4: [10.328725991964832, 6.872221589527881]
  joint5: [-0.26859311298061533, -0.1519581289753202]
  joint6: [0.7335673267108307, 1.1033985676884983]
  joint7: [-3.146504331814582, -2.2886474511655246]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: joint1, quantity: position, urdf_limit: true}
- {joint: joint3, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, urdf_limit: true}
- {joint: joint6, quantity: position, urdf_limit: true}
- {joint: joint7, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
