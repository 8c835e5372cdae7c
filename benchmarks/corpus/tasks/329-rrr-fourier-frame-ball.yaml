# corpus task 329-rrr-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist'], bounds ['clearance'], 1 obstacles, far (passive excursion 0.55)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [wrist]
horizon: 2.09
start:
  shoulder: [-0.9954, 0.0]
  elbow: [-1.0792, 0.0]
  wrist: [1.1736, 0.0]
goal:
  frame: link3
  position: [-0.5384513666774096, -0.823060401545008, 0.0]
  axes: [x, y]
  point: [0.3, 0.0, 0.0]
control: {basis: fourier, harmonics: 3}
bounds:
- distance: [all, ball]
  lower: 0.1938
obstacles:
- name: ball
  shape: sphere
  radius: 0.073
  position: [0.6926442948950385, 0.10013855124311767, 0.0]
solver: {tolerance: 1.0e-06}
