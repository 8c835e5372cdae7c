# corpus task 133-rr-legendre-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['elbow'], bounds ['torque'], 0 obstacles, far (passive excursion 0.649)
robot:
  urdf: ../../../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.082}
horizon: 1.82
start:
  shoulder: [0.9093, 0.0]
  elbow: [-0.7871, 0.0]
goal:
  shoulder: [2.5436210799253822, 2.9164872955827157]
  elbow: [-1.4057484360492174, 0.6754425785922084]
control: {basis: legendre, degree: 7}
bounds:
- {joint: shoulder, quantity: torque, lower: -0.0102856062768229, upper: 1.5037875380099885}
solver: {tolerance: 1.0e-05}
