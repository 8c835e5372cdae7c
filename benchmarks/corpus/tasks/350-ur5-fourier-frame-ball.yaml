# corpus task 350-ur5-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds ['torque', 'position', 'clearance'], 1 obstacles, far (passive excursion 1.189)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.255}
horizon: 1.96
start:
  shoulder_pan_joint: [0.7399, 0.0]
  shoulder_lift_joint: [-1.6253, 0.0]
  elbow_joint: [1.8134, 0.0]
  wrist_1_joint: [-1.5521, 0.0]
  wrist_2_joint: [-1.5385, 0.0]
  wrist_3_joint: [-0.2861, 0.0]
goal:
  frame: tool0
  position: [-0.011089049783457414, 0.0997165985977028, 0.24977556479310384]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: shoulder_pan_joint, quantity: torque, lower: -2.690544960899709, upper: 9.798459485163285}
- {joint: wrist_2_joint, quantity: position, lower: -3.580730142476808, upper: -1.4841588377573713}
- distance: [all, ball]
  lower: 0.0216
obstacles:
- name: ball
  shape: sphere
  radius: 0.063
  position: [-0.2596641607411085, 0.3294838718749013, 0.15916417338696792]
solver: {tolerance: 1.0e-06}
