# example-robot-data's double_pendulum as an ACROBOT: the shoulder (joint1) is passive, the
# elbow (joint2) drives. Swing-up from hanging at rest (joint1 = pi; 0 is upright) to upright at
# rest in 3 s, with gravity and the URDF's <dynamics damping> (0.05 N m s/rad) on both joints.
# The light links make it violent: the elbow accelerates up to ~500 rad/s^2. Such fast motion
# needs a fine grid to pass the dense re-simulation: rk8 x 600.
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint1]
horizon: 3.0
start: {joint1: [pi, 0], joint2: [0, 0]}
goal:  {joint1: [0, 0], joint2: [0, 0]}
control:
  harmonics: 8
solver:
  integrator: rk8
  steps: 600
