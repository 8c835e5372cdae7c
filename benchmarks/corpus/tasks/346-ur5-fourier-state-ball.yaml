# corpus task 346-ur5-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow_joint'], bounds ['clearance'], 1 obstacles, swing-up (passive excursion 4.47)
robot:
  urdf: example-robot-data:ur5
  passive: [elbow_joint]
horizon: 2.83
start:
  shoulder_pan_joint: [-0.7551, 0.0]
  shoulder_lift_joint: [-1.3597, 0.0]
  elbow_joint: [1.2636, 0.0]
  wrist_1_joint: [-1.8867, 0.0]
  wrist_2_joint: [-1.6399, 0.0]
  wrist_3_joint: [0.6429, 0.0]
goal:
  shoulder_pan_joint: [-0.2647259650452392, 0.6145087461769093]
  shoulder_lift_joint: [-2.4956069640362193, -0.18599087809133025]
  elbow_joint: [5.342669336029485, -3.870167102299669]
  wrist_1_joint: [3.96269492362816, 3.2201394838574533]
  wrist_2_joint: [-0.15144575597640084, 1.0068535294009717]
  wrist_3_joint: [-0.8167224374391566, -1.0958390259807196]
control: {basis: fourier, harmonics: 2}
bounds:
- distance: [all, ball]
  lower: 0.028
obstacles:
- name: ball
  shape: sphere
  radius: 0.034
  position: [-0.0912159318079388, 0.065714341308905, -0.10652832491080305]
solver: {tolerance: 1.0e-06}
