# corpus task 264-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['urdf_limit'], 0 obstacles, swing-up (passive excursion 4.751)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.91
start:
  shoulder_pan_joint: [0.382, 0.0]
  shoulder_lift_joint: [-1.7922, 0.0]
  elbow_joint: [1.7337, 0.0]
  wrist_1_joint: [-1.7177, 0.0]
  wrist_2_joint: [-1.4763, 0.0]
  wrist_3_joint: [0.617, 0.0]
goal:
  shoulder_pan_joint: [2.031024048410289, 1.3875996131108947]
  shoulder_lift_joint: [5.986314150026277, 4.051491564374485]
  elbow_joint: [0.32947211122417625, 6.893891457605059]
  wrist_1_joint: [-1.9237380430207722, -0.5140532126993416]
  wrist_2_joint: [-3.422719580945856, -1.0507476341996054]
  wrist_3_joint: [3.1377141626636615, 2.982687173809783]
control: {basis: legendre, degree: 5}
bounds:
- {joint: shoulder_pan_joint, quantity: position, urdf_limit: true}
- {joint: shoulder_lift_joint, quantity: position, urdf_limit: true}
- {joint: wrist_1_joint, quantity: position, urdf_limit: true}
- {joint: wrist_2_joint, quantity: position, urdf_limit: true}
- {joint: wrist_3_joint, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-05}
