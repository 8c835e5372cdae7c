# corpus task 302-kinova-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['position', 'velocity'], 0 obstacles, swing-up (passive excursion 4.392)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.188}
horizon: 1.87
start:
  j2s6s200_joint_1: [0.1662, 0.0]
  j2s6s200_joint_2: [4.3287, 0.0]
  j2s6s200_joint_3: [3.9652, 0.0]
  j2s6s200_joint_4: [-0.9518, 0.0]
  j2s6s200_joint_5: [2.5026, 0.0]
  j2s6s200_joint_6: [0.9497, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.3393206414183514, 0.7771931069450142, 0.7249953323326875]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: j2s6s200_joint_4, quantity: position, lower: -1.206083474648641, upper: 3.220740915731789}
- {joint: all, quantity: velocity, lower: -12.635275451814843, upper: 12.635275451814843}
solver: {tolerance: 0.0001}
