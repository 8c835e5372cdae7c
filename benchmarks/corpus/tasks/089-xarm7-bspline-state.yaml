# corpus task 089-xarm7-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint4'], bounds none, 0 obstacles, far (passive excursion 1.488)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint4]
horizon: 1.9
start:
  joint1: [-0.0424, 0.0]
  joint2: [0.9292, 0.0]
  joint3: [-0.6729, 0.0]
  joint4: [1.7628, 0.0]
  joint5: [-0.1746, 0.0]
  joint6: [1.9857, 0.0]
  joint7: [0.2882, 0.0]
goal:
  joint1: [-0.6081496983920663, -0.5106128949674131]
  joint2: [0.4185788713689658, -0.22895080136745088]
  joint3: [-0.3012470896930701, 0.49082225446571315]
  joint4: [0.2743706538355823, -0.2421246067502432]
  joint5: [0.7263234168085457, 0.6396635572487274]
  joint6: [2.1754520496990417, 0.27335400526298387]
  joint7: [0.40625550241942493, 0.4053125975464556]
control: {basis: bspline, knots: 8}
solver: {tolerance: 0.0001}
