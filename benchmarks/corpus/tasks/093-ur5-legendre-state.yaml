# corpus task 093-ur5-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['wrist_1_joint'], bounds none, 0 obstacles, near (passive excursion 0.49)
robot:
  urdf: example-robot-data:ur5
  passive: [wrist_1_joint]
  friction: {wrist_1_joint: 0.163}
horizon: 2.68
start:
  shoulder_pan_joint: [0.121, 0.0]
  shoulder_lift_joint: [-1.6961, 0.0]
  elbow_joint: [1.422, 0.0]
  wrist_1_joint: [-1.4997, 0.0]
  wrist_2_joint: [-1.6976, 0.0]
  wrist_3_joint: [0.6647, 0.0]
goal:
  shoulder_pan_joint: [-0.6393967804845908, -1.371069197904605]
  shoulder_lift_joint: [5.070256214194891, 4.437158004593212]
  elbow_joint: [-3.4380626679387576, -4.556958930069187]
  wrist_1_joint: [-1.0096989225008686, 0.1579657110476313]
  wrist_2_joint: [3.3636999776548304, 4.603065242964693]
  wrist_3_joint: [-1.2235917047107614, -1.2816616460212225]
control: {basis: legendre, degree: 3}
solver: {tolerance: 1.0e-06}
