# corpus task 343-xarm7-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['position', 'torque', 'clearance'], 1 obstacles, near (passive excursion 0.123)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 2.56
start:
  joint1: [0.2802, 0.0]
  joint2: [0.888, 0.0]
  joint3: [-0.7069, 0.0]
  joint4: [0.6987, 0.0]
  joint5: [-0.0175, 0.0]
  joint6: [1.2297, 0.0]
  joint7: [0.8351, 0.0]
goal:
  joint1: [-1.5498812127938248, -0.9390437822699048]
  joint2: [-0.652053586424935, -1.5419059385960707]
  joint3: [1.3500938451750735, 1.2421768699477407]
  joint4: [0.2389085930705076, -0.4348968320666672]
  joint5: [-1.1441262236279732, -0.33670814661695814]
  joint6: [1.1149649239940564, -0.2768193786833957]
  joint7: [-0.38901740307043775, -0.8910812819268398]
control: {basis: legendre, degree: 4}
bounds:
- {joint: joint6, quantity: position, lower: 1.074480660955255, upper: 1.262080967405319}
- {joint: joint4, quantity: torque, lower: 1.552572477527946, upper: 6.468325140114409}
- distance: [all, ball]
  lower: 0.0443
obstacles:
- name: ball
  shape: sphere
  radius: 0.036
  position: [0.1199078517501951, 0.26220778441798764, 0.21486378533817965]
solver: {tolerance: 1.0e-05}
