# corpus task 187-kinova-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_3'], bounds ['velocity'], 0 obstacles, swing-up (passive excursion 3.598)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_3]
  friction: {j2s6s200_joint_3: 0.269}
horizon: 2.63
start:
  j2s6s200_joint_1: [0.7558, 0.0]
  j2s6s200_joint_2: [4.24, 0.0]
  j2s6s200_joint_3: [1.4672, 0.0]
  j2s6s200_joint_4: [-0.6713, 0.0]
  j2s6s200_joint_5: [3.956, 0.0]
  j2s6s200_joint_6: [-0.8284, 0.0]
goal:
  j2s6s200_joint_1: [-1.60928709917242, -1.1460743291336983]
  j2s6s200_joint_2: [1.1888148676782027, -1.8139812336882717]
  j2s6s200_joint_3: [-2.1303329866438108, -1.6189804062995072]
  j2s6s200_joint_4: [-2.123330155452576, -0.7949372220314607]
  j2s6s200_joint_5: [3.234001897356478, -0.2125283257333045]
  j2s6s200_joint_6: [-1.2248841323469353, -0.2625785307182429]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -2.2645591939752303, upper: 2.2645591939752303}
solver: {tolerance: 1.0e-05}
