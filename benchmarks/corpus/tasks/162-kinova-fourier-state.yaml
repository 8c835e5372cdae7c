# corpus task 162-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['acceleration'], 0 obstacles, swing-up (passive excursion 4.031)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.066}
horizon: 2.96
start:
  j2s6s200_joint_1: [0.8165, 0.0]
  j2s6s200_joint_2: [1.7855, 0.0]
  j2s6s200_joint_3: [2.8557, 0.0]
  j2s6s200_joint_4: [-0.2286, 0.0]
  j2s6s200_joint_5: [3.3212, 0.0]
  j2s6s200_joint_6: [-0.3114, 0.0]
goal:
  j2s6s200_joint_1: [-2.94891539685834, -2.7691055682418]
  j2s6s200_joint_2: [6.060916605965523, 2.7150672964459086]
  j2s6s200_joint_3: [1.9529263869156617, 0.16962662336206588]
  j2s6s200_joint_4: [4.485733625835839, 2.858062642359104]
  j2s6s200_joint_5: [4.207680872702117, 3.0620469330178635]
  j2s6s200_joint_6: [-0.11773846977197581, 0.3855694822101038]
control: {basis: fourier, harmonics: 5}
bounds:
- {joint: j2s6s200_joint_4, quantity: acceleration, lower: -0.6297888435080722, upper: 2.1532659096055795}
solver: {tolerance: 1.0e-06}
