# corpus task 007-pendubot-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint2'], bounds ['position', 'velocity', 'torque'], 0 obstacles, swing-up (passive excursion 2.268)
robot:
  urdf: example-robot-data:double_pendulum
  passive: [joint2]
  friction: {joint2: 0.068}
horizon: 2.42
start:
  joint1: [-0.0806, 0.0]
  joint2: [-0.0389, 0.0]
goal:
  joint1: [-8.611596522606408, -9.039904318772967]
  joint2: [2.2184035960291224, -0.8966111728391741]
control: {basis: legendre, degree: 5}
bounds:
- {joint: joint1, quantity: position, lower: -8.841505104724742, upper: 0.14930858211833342}
- {joint: all, quantity: velocity, lower: -11.199655770391415, upper: 11.199655770391415}
- {joint: joint1, quantity: torque, lower: -1.1217042544042117, upper: 0.7673255205252905}
solver: {tolerance: 1.0e-06}
