# corpus task 032-ur5-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['acceleration', 'torque', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 2.205)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.157}
horizon: 2.27
start:
  shoulder_pan_joint: [0.0804, 0.0]
  shoulder_lift_joint: [-1.2154, 0.0]
  elbow_joint: [1.6792, 0.0]
  wrist_1_joint: [-1.7084, 0.0]
  wrist_2_joint: [-1.6081, 0.0]
  wrist_3_joint: [-0.7762, 0.0]
goal:
  frame: tool0
  position: [0.05007878873344949, -0.23412600454059207, 0.26809321516526136]
  axes: [x, y]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: wrist_3_joint, quantity: acceleration, lower: -0.16009639307809603, upper: 1.1859097714541724}
- {joint: wrist_3_joint, quantity: torque, lower: -0.14739800135812328, upper: 0.20759517135539768}
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
