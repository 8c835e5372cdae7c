# corpus task 351-rr-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['shoulder'], bounds ['urdf_limit', 'clearance'], 1 obstacles, near (passive excursion 0.056)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [shoulder]
  friction: {shoulder: 0.163}
horizon: 1.88
start:
  shoulder: [-0.0092, 0.0]
  elbow: [1.2066, 0.0]
goal:
  shoulder: [-0.06556418098779036, -0.08349876556103496]
  elbow: [1.5784691247169147, 0.7279452639436386]
control: {basis: legendre, degree: 7}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- distance: [all, ball]
  lower: 0.0469
obstacles:
- name: ball
  shape: sphere
  radius: 0.037
  position: [0.3934423298845361, 0.4416453263798122, 0.0]
solver: {tolerance: 1.0e-06}
