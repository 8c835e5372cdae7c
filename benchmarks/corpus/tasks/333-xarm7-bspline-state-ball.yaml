# corpus task 333-xarm7-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['urdf_limit', 'position', 'acceleration', 'clearance'], 1 obstacles, near (passive excursion 0.1)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.8
start:
  joint1: [0.9666, 0.0]
  joint2: [1.0274, 0.0]
  joint3: [0.8144, 0.0]
  joint4: [2.004, 0.0]
  joint5: [-0.0034, 0.0]
  joint6: [2.0363, 0.0]
  joint7: [-0.5537, 0.0]
goal:
  joint1: [1.0596289963607677, 0.047791358279988455]
  joint2: [0.9513926353777433, -0.1025571933349849]
  joint3: [0.8601358293751932, 0.08877398694731559]
  joint4: [1.9755065232949358, -0.02814770542014553]
  joint5: [0.0061580038690665145, 0.016042774480011967]
  joint6: [2.1363940202136127, 0.05702620276140455]
  joint7: [-0.7197893060623091, -0.19006665808918397]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: joint5, quantity: position, lower: -0.010817886687492072, upper: 0.008461881345119396}
- {joint: joint1, quantity: acceleration, lower: -0.24063791725258582, upper: 0.2920462556361416}
- distance: [all, ball]
  lower: 0.0146
obstacles:
- name: ball
  shape: sphere
  radius: 0.057
  position: [-0.15469246570894557, 0.6046084078153768, 0.27944365029938256]
solver: {tolerance: 1.0e-06}
