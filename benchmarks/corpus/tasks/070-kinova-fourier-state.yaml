# corpus task 070-kinova-fourier-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['j2s6s200_joint_5'], bounds ['acceleration', 'position', 'torque'], 0 obstacles, swing-up (passive excursion 3.546)
robot:
  urdf: example-robot-data:kinova
  passive: [j2s6s200_joint_5]
  friction: {j2s6s200_joint_5: 0.078}
horizon: 1.8
start:
  j2s6s200_joint_1: [-0.717, 0.0]
  j2s6s200_joint_2: [3.8633, 0.0]
  j2s6s200_joint_3: [3.5833, 0.0]
  j2s6s200_joint_4: [-0.3063, 0.0]
  j2s6s200_joint_5: [3.4866, 0.0]
  j2s6s200_joint_6: [-0.5651, 0.0]
goal:
  j2s6s200_joint_1: [2.707634726139221, 3.3387125657659724]
  j2s6s200_joint_2: [3.9286933907199644, -0.24419130137117862]
  j2s6s200_joint_3: [3.724592328748375, 0.1167520128794382]
  j2s6s200_joint_4: [-2.3644373457045664, -3.0543028264001886]
  j2s6s200_joint_5: [6.4772925487406345, 1.0392847353251868]
  j2s6s200_joint_6: [0.8947274116696707, 1.6542864093834]
control: {basis: fourier, harmonics: 4}
bounds:
- {joint: j2s6s200_joint_1, quantity: acceleration, lower: 0.6101388628804276, upper: 3.1142506424905765}
- {joint: j2s6s200_joint_1, quantity: position, lower: -0.9070588439512534, upper: 2.8976935700904742}
- {joint: j2s6s200_joint_1, quantity: torque, lower: -1.367197382052348, upper: 3.9832300812221124}
solver: {tolerance: 1.0e-05}
