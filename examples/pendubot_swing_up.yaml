# example-robot-data's double_pendulum as a PENDUBOT: the shoulder (joint1) drives, the elbow
# (joint2) is passive. Swing-up from hanging at rest (joint1 = pi; 0 is upright) to upright at
# rest in 2 s, with gravity and the URDF's <dynamics damping> (0.05 N m s/rad).
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
horizon: 2.0
start: {joint1: [pi, 0], joint2: [0, 0]}
goal:  {joint1: [0, 0], joint2: [0, 0]}
control:
  harmonics: 4
solver:
  integrator: rk8
  steps: 100
