# corpus task 227-panda-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['panda_joint7'], bounds ['urdf_limit', 'acceleration', 'position'], 0 obstacles, near (passive excursion 0.144)
robot:
  urdf: example-robot-data:panda
  passive: [panda_joint7]
  friction: {panda_joint7: 0.274}
horizon: 1.97
start:
  panda_joint1: [0.1765, 0.0]
  panda_joint2: [-0.4671, 0.0]
  panda_joint3: [1.6958, 0.0]
  panda_joint4: [-0.7927, 0.0]
  panda_joint5: [-0.0113, 0.0]
  panda_joint6: [1.8089, 0.0]
  panda_joint7: [1.3896, 0.0]
  panda_finger_joint1: [0.0161, 0.0]
  panda_finger_joint2: [0.0292, 0.0]
goal:
  panda_joint1: [0.5145957498929676, 0.49247732637054253]
  panda_joint2: [-0.48257654503162245, 0.06772828953315534]
  panda_joint3: [2.307803869485881, 0.4601827316505699]
  panda_joint4: [-2.2207384222523, -1.3309901066808687]
  panda_joint5: [-0.26197057421069664, -0.6353245272626932]
  panda_joint6: [2.186775062244983, 0.6301975027795519]
  panda_joint7: [1.5331116257149175, 0.04115575354683107]
  panda_finger_joint1: [0.0028797496744865847, -0.01438048396793984]
  panda_finger_joint2: [0.03585216339060526, 0.008675147763993375]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
- {joint: panda_joint4, quantity: acceleration, lower: -1.1666652185517008, upper: -0.1488834638783919}
- {joint: panda_joint3, quantity: position, lower: 1.658316978465751, upper: 2.34528689102013}
solver: {tolerance: 0.0001}
