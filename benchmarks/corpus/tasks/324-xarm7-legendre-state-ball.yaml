# corpus task 324-xarm7-legendre-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds ['acceleration', 'position', 'clearance'], 1 obstacles, swing-up (passive excursion 2.025)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 2.15
start:
  joint1: [-0.2027, 0.0]
  joint2: [-0.2956, 0.0]
  joint3: [0.3145, 0.0]
  joint4: [2.3375, 0.0]
  joint5: [0.6004, 0.0]
  joint6: [1.7452, 0.0]
  joint7: [0.6394, 0.0]
goal:
  joint1: [4.421796113325378, 5.173095809471575]
  joint2: [3.3102741768116557, 3.6422049791073534]
  joint3: [-2.9366021178222326, -2.2950817920472817]
  joint4: [1.2455143281373202, 2.846240283845729]
  joint5: [-5.727595046033101, -3.9332370103039755]
  joint6: [-3.3171029548520274, -5.12893574347311]
  joint7: [-0.6233462747204966, -1.4133070533934218]
control: {basis: legendre, degree: 5}
bounds:
- {joint: joint3, quantity: acceleration, lower: -2.8801490606109352, upper: 0.10815576817839956}
- {joint: joint5, quantity: position, lower: -6.2682338107872235, upper: 1.1410387647541227}
- distance: [all, ball]
  lower: 0.0696
obstacles:
- name: ball
  shape: sphere
  radius: 0.035
  position: [0.28092540662815846, 0.22232810319048227, 0.7525512666956379]
solver: {tolerance: 1.0e-06}
