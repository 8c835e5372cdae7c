# corpus task 146-panda-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['position', 'acceleration'], 0 obstacles, far (passive excursion 0.806)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.055}
horizon: 2.19
start:
  panda_joint1: [-1.4804, 0.0]
  panda_joint2: [-0.447, 0.0]
  panda_joint3: [-0.3406, 0.0]
  panda_joint4: [-1.1981, 0.0]
  panda_joint5: [1.3252, 0.0]
  panda_joint6: [1.7947, 0.0]
  panda_joint7: [-0.0875, 0.0]
  panda_finger_joint1: [0.0134, 0.0]
  panda_finger_joint2: [0.0288, 0.0]
goal:
  panda_joint1: [-1.2412320486658424, 0.17578383671725037]
  panda_joint2: [-0.0013045365160873016, 0.28549954243529746]
  panda_joint3: [-0.38297845233504924, 0.040463472739233584]
  panda_joint4: [-1.5836477103105735, -0.23358848132972773]
  panda_joint5: [1.3239531207900037, -0.006057408685510196]
  panda_joint6: [1.585433969954142, -0.10613906474726732]
  panda_joint7: [0.7189466694445797, 0.15102538455399486]
  panda_finger_joint1: [0.016380143418352616, 0.0023348032264217332]
  panda_finger_joint2: [0.025886692519779094, -0.001181394835456133]
control: {basis: bspline, knots: 6}
bounds:
- {joint: panda_finger_joint2, quantity: position, lower: 0.02582526402082547, upper: 0.028868549554321953}
- {joint: panda_joint3, quantity: acceleration, lower: -0.27243523039154516, upper: 0.2789258358506684}
solver: {tolerance: 1.0e-06}
