# corpus task 345-rrr-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['velocity', 'torque', 'clearance'], 1 obstacles, far (passive excursion 1.681)
robot:
  urdf: ../../../urdf/rrr.urdf
  passive: [elbow]
horizon: 2.4
start:
  shoulder: [0.3894, 0.0]
  elbow: [0.0562, 0.0]
  wrist: [0.714, 0.0]
goal:
  shoulder: [-0.9939563382118487, -0.1699100923908011]
  elbow: [1.5879121676373336, 0.9077503768033324]
  wrist: [-6.931368190878002, -6.568023545238122]
control: {basis: fourier, harmonics: 2}
bounds:
- {joint: all, quantity: velocity, lower: -7.654964222078794, upper: 7.654964222078794}
- {joint: wrist, quantity: torque, lower: -0.25062949874760176, upper: 0.0017339027684893267}
- distance: [all, ball]
  lower: 0.0893
obstacles:
- name: ball
  shape: sphere
  radius: 0.072
  position: [-0.19277899644141314, 0.1591736741142882, 0.0]
solver: {tolerance: 1.0e-06}
