# corpus task 328-xarm7-fourier-state-ball (seed 2027): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['velocity', 'clearance'], 1 obstacles, near (passive excursion 0.397)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.74
start:
  joint1: [-0.6049, 0.0]
  joint2: [-0.142, 0.0]
  joint3: [0.2983, 0.0]
  joint4: [1.1085, 0.0]
  joint5: [-0.9735, 0.0]
  joint6: [-0.4872, 0.0]
  joint7: [0.2822, 0.0]
goal:
  joint1: [-0.7236088698691303, -0.31104046847692]
  joint2: [0.13283224131149238, 0.8731200636851117]
  joint3: [1.5758214833727857, 1.3487950428097395]
  joint4: [1.3631818463969594, 0.38984647014533264]
  joint5: [-0.9780017386822634, -0.18817318394968807]
  joint6: [-0.09031221680179928, 0.34138363106636865]
  joint7: [1.2885735775209117, 1.4786545479849442]
control: {basis: fourier, harmonics: 3}
bounds:
- {joint: all, quantity: velocity, lower: -1.6670673244561462, upper: 1.6670673244561462}
- distance: [all, ball]
  lower: 0.0967
obstacles:
- name: ball
  shape: sphere
  radius: 0.03
  position: [0.37213918839300547, 0.6009278414107422, 0.49435337001859536]
solver: {tolerance: 1.0e-06}
