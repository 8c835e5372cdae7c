# corpus task 353-ur5-bspline-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['velocity', 'clearance'], 1 obstacles, swing-up (passive excursion 3.329)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
  friction: {elbow_joint: 0.16}
horizon: 2.03
start:
  shoulder_pan_joint: [-0.6232, 0.0]
  shoulder_lift_joint: [-1.5241, 0.0]
  elbow_joint: [1.5047, 0.0]
  wrist_1_joint: [-1.5888, 0.0]
  wrist_2_joint: [-1.3822, 0.0]
  wrist_3_joint: [0.9132, 0.0]
goal:
  shoulder_pan_joint: [-1.2764891084985988, 0.0367618354995069]
  shoulder_lift_joint: [-2.5062307815705096, -0.47951577465165185]
  elbow_joint: [3.7590105107688063, 5.227777005156272]
  wrist_1_joint: [-1.8804905232269369, 0.08634579800784874]
  wrist_2_joint: [-3.0757932044481646, -0.9267495314989721]
  wrist_3_joint: [2.3718874897528774, 1.0432549075732183]
control: {basis: bspline, knots: 6}
bounds:
- {joint: all, quantity: velocity, lower: -6.581638047039125, upper: 6.581638047039125}
- distance: [all, ball]
  lower: 0.3071
obstacles:
- name: ball
  shape: sphere
  radius: 0.064
  position: [0.4634270265082611, 0.6953948552778398, 0.02045395276323972]
solver: {tolerance: 1.0e-06}
