# corpus task 171-kinova-bspline-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['velocity', 'position'], 0 obstacles, swing-up (passive excursion 4.161)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.255}
horizon: 2.91
start:
  j2s6s200_joint_1: [0.1554, 0.0]
  j2s6s200_joint_2: [4.1284, 0.0]
  j2s6s200_joint_3: [3.7238, 0.0]
  j2s6s200_joint_4: [-0.4045, 0.0]
  j2s6s200_joint_5: [3.8826, 0.0]
  j2s6s200_joint_6: [-0.1144, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.06624809684078037, -0.5719612891645428, 0.016500054997956037]
  axes: [x, y, z]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -8.971417817729199, upper: 8.971417817729199}
- {joint: j2s6s200_joint_2, quantity: position, lower: 4.111507690715026, upper: 4.262909265086151}
solver: {tolerance: 1.0e-05}
