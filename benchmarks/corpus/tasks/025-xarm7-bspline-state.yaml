# corpus task 025-xarm7-bspline-state (seed 2026): feasible by construction, its certificate lambda* in
# certificates.json. passive ['joint6'], bounds ['urdf_limit'], 0 obstacles, near (passive excursion 0.357)
robot:
  urdf: example-robot-data:xarm7
  passive: [joint6]
horizon: 1.84
start:
  joint1: [-0.143, 0.0]
  joint2: [-0.3177, 0.0]
  joint3: [0.4377, 0.0]
  joint4: [1.9857, 0.0]
  joint5: [-0.0991, 0.0]
  joint6: [1.0272, 0.0]
  joint7: [-0.238, 0.0]
goal:
  joint1: [-0.4469034467299402, -0.014695235160616089]
  joint2: [-1.270798820454242, -0.3938616970361213]
  joint3: [1.1806291867928267, 0.6973602151410693]
  joint4: [3.217246422318691, 0.8726770006801208]
  joint5: [0.3005589939803579, 0.12533926494401496]
  joint6: [1.3747584636519652, 0.013931722899947098]
  joint7: [-0.4876679599250526, -0.13310366119453315]
control: {basis: bspline, knots: 8}
bounds:
- {joint: all, quantity: position, urdf_limit: true}
solver: {tolerance: 1.0e-06}
