# corpus task 064-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint', 'wrist_3_joint'], bounds ['urdf_limit'], 0 obstacles, far (passive excursion 1.988)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint, wrist_3_joint]
horizon: 2.02
start:
  shoulder_pan_joint: [-0.4692, 0.0]
  shoulder_lift_joint: [-1.3405, 0.0]
  elbow_joint: [1.5292, 0.0]
  wrist_1_joint: [-1.6877, 0.0]
  wrist_2_joint: [-1.8906, 0.0]
  wrist_3_joint: [-0.3195, 0.0]
goal:
  shoulder_pan_joint: [-0.45545815017676083, -0.10391168320230958]
  shoulder_lift_joint: [-1.9369406832271998, -0.46118862339451555]
  elbow_joint: [1.5131501672435972, -0.02050860258475764]
  wrist_1_joint: [0.3000207889478877, 1.6404843091911478]
  wrist_2_joint: [-1.935582586009654, 0.15849311856360146]
  wrist_3_joint: [0.13946633841542777, 0.37284916906377075]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
