# corpus task 239-xarm7-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['position'], 0 obstacles, far (passive excursion 0.669)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 2.32
start:
  joint1: [-0.9735, 0.0]
  joint2: [0.3644, 0.0]
  joint3: [-0.6524, 0.0]
  joint4: [1.1826, 0.0]
  joint5: [-0.2262, 0.0]
  joint6: [0.6786, 0.0]
  joint7: [0.4401, 0.0]
goal:
  joint1: [-7.717634133798316, -6.214611510724894]
  joint2: [2.469468465271073, 1.3655541613703528]
  joint3: [2.1104667290917765, 3.641692859361266]
  joint4: [5.218314034941136, 3.328637848576171]
  joint5: [-1.4569741632680446, -1.0419914715432972]
  joint6: [1.3413390400426934, 0.17593431451065533]
  joint7: [-5.022279551169515, -4.458025476403706]
control: {basis: legendre, degree: 4}
bounds:
- {joint: joint2, quantity: position, lower: 0.10548584638884306, upper: 2.72838261888223}
solver: {tolerance: 0.0001}
