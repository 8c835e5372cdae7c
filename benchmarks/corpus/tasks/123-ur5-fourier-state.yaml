# corpus task 123-ur5-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 3.182)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 1.79
start:
  shoulder_pan_joint: [-0.6355, 0.0]
  shoulder_lift_joint: [-1.5728, 0.0]
  elbow_joint: [1.6286, 0.0]
  wrist_1_joint: [-1.2729, 0.0]
  wrist_2_joint: [-1.4499, 0.0]
  wrist_3_joint: [-0.1303, 0.0]
goal:
  shoulder_pan_joint: [-4.3997863490735165, -4.94987921150887]
  shoulder_lift_joint: [-2.2737903394471077, -0.8197869788318479]
  elbow_joint: [2.388152335584671, 0.048285726486582387]
  wrist_1_joint: [-2.307111211328754, 0.9635849092762901]
  wrist_2_joint: [-2.8297239597311195, -1.1001263771218126]
  wrist_3_joint: [-5.106419120994697, -4.6222187429554245]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
