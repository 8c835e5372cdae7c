# corpus task 332-rr-legendre-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['acceleration', 'velocity', 'clearance'], 1 obstacles, near (passive excursion 0.087)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.13}
horizon: 2.71
start:
  shoulder: [0.0935, 0.0]
  elbow: [1.2708, 0.0]
goal:
  frame: tip
  position: [0.7136809552674128, 0.34185768152785584, 0.0]
  axes: [x, y]
control: {basis: legendre, degree: 7}
bounds:
- {joint: shoulder, quantity: acceleration, lower: -0.6866935443217567, upper: 2.8247259586745703}
- {joint: all, quantity: velocity, lower: -0.36578863451005555, upper: 0.36578863451005555}
- distance: [all, ball]
  lower: 0.1974
obstacles:
- name: ball
  shape: sphere
  radius: 0.051
  position: [-0.49837404665220414, -0.04029031674616917, 0.0]
solver: {tolerance: 0.0001}
