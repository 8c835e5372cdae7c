# corpus task 196-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['position', 'torque'], 0 obstacles, swing-up (passive excursion 3.178)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.26
start:
  shoulder_pan_joint: [-0.3454, 0.0]
  shoulder_lift_joint: [-1.6868, 0.0]
  elbow_joint: [1.6798, 0.0]
  wrist_1_joint: [-1.5509, 0.0]
  wrist_2_joint: [-1.6694, 0.0]
  wrist_3_joint: [0.5281, 0.0]
goal:
  shoulder_pan_joint: [-1.1599088711054955, -0.9880161378919474]
  shoulder_lift_joint: [-1.8686951084985561, -0.37429617253927044]
  elbow_joint: [3.9629683833132585, 5.990283145105248]
  wrist_1_joint: [-0.5465537063416359, 1.1480131755114547]
  wrist_2_joint: [0.07857625725480945, 1.2408328594406723]
  wrist_3_joint: [0.9467642871801726, 0.20415325931796394]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: wrist_2_joint, quantity: position, lower: -1.7293047084714144, upper: 0.13848096572622373}
- {joint: shoulder_lift_joint, quantity: torque, lower: -14.351051047664823, upper: 34.998399197550356}
solver: {tolerance: 0.0001}
