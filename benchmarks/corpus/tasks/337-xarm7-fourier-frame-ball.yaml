# corpus task 337-xarm7-fourier-frame-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['acceleration', 'urdf_limit', 'clearance'], 1 obstacles, far (passive excursion 0.588)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.59
start:
  joint1: [-0.5568, 0.0]
  joint2: [-0.1838, 0.0]
  joint3: [-0.8595, 0.0]
  joint4: [2.2037, 0.0]
  joint5: [-0.4139, 0.0]
  joint6: [0.6443, 0.0]
  joint7: [-0.6418, 0.0]
goal:
  frame: link_eef
  position: [0.35042321401714616, 0.18725509359374132, 0.9062543060216263]
  axes: [x, y, z]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: joint3, quantity: acceleration, lower: -2.6032445361409495, upper: 1.8267310563462975}
- {joint: all, quantity: position, urdf_limit: true}
- distance: [all, ball]
  lower: 0.0647
obstacles:
- name: ball
  shape: sphere
  radius: 0.038
  position: [0.40034957947481337, -0.06003771829267568, 0.8955908953099548]
solver: {tolerance: 1.0e-06}
