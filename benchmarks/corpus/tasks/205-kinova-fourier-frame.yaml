# corpus task 205-kinova-fourier-frame (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['acceleration', 'velocity', 'urdf_limit'], 0 obstacles, swing-up (passive excursion 4.983)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
horizon: 1.68
start:
  j2s6s200_joint_1: [-0.4678, 0.0]
  j2s6s200_joint_2: [4.2201, 0.0]
  j2s6s200_joint_3: [2.0332, 0.0]
  j2s6s200_joint_4: [-0.0628, 0.0]
  j2s6s200_joint_5: [2.0, 0.0]
  j2s6s200_joint_6: [0.3729, 0.0]
goal:
  frame: j2s6s200_end_effector
  position: [-0.3359828903074491, -0.3571730017625645, 0.5627067027918751]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: j2s6s200_joint_4, quantity: acceleration, lower: -1.3287905571899756, upper: 0.8260002577018274}
- {joint: all, quantity: velocity, lower: -16.330433902037807, upper: 16.330433902037807}
- {joint: j2s6s200_joint_2, quantity: position, urdf_limit: true}
- {joint: j2s6s200_joint_3, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
