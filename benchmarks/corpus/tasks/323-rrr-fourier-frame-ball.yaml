# corpus task 323-rrr-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['clearance'], 1 obstacles, far (passive excursion 1.121)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.79
start:
  shoulder: [-0.4698, 0.0]
  elbow: [-0.7842, 0.0]
  wrist: [-0.2011, 0.0]
goal:
  frame: link3
  position: [0.4555870964389445, -1.0157110830004408, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: fourier, harmonics: 5}
bounds:
- distance: [all, ball]
  lower: 0.1045
obstacles:
- name: ball
  shape: sphere
  radius: 0.064
  position: [-0.24912697149384508, -0.020874675429929386, 0.0]
solver: {tolerance: 0.0001}
