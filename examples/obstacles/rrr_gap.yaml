# The planar three-link arm (urdf/rrr.urdf, horizontal plane) reaches between two boxes: from
# folded, with its tip below the boxes, to stretched out along x with its wrist and hand in the
# 0.24 m gap between them and its tip beyond it.  The shoulder and the elbow drive; the wrist is
# passive, with the URDF's viscous friction (0.02 N m s/rad), and swings as the arm moves.
#
# The plan without the boxes sweeps the hand through the lower one (-0.08 m).  Planned around
# the boxes at full size from lambda0, the hand cuts into a box's corner and stalls there, where
# the penetration's gradient jumps between the faces; grow_obstacles plans the arm without the
# boxes first, then around boxes grown from a quarter of their size, so that every iterate stays
# outside them.  beta = 200 lets the plan run 1-2 cm from the boxes (at the default 100 the
# penalty of a wrist that must rest in the gap stays above its target).
robot:
  urdf: ../../urdf/rrr.urdf
  passive: [wrist]
horizon: 3.0
start: {shoulder: [0.8, 0], elbow: [-2.2, 0], wrist: [0, 0]}
goal:  {shoulder: [0, 0], elbow: [0, 0], wrist: [0, 0]}
obstacles:
  - {name: upper, shape: box, size: [0.1, 0.1, 0.2], position: [0.95, 0.17, 0]}
  - {name: lower, shape: box, size: [0.1, 0.1, 0.2], position: [0.95, -0.17, 0]}
bounds:
  - {distance: [all, all], lower: 0.01}
control:
  harmonics: 5
solver:
  beta: 200
  grow_obstacles: 4
  integrator: rk8
  steps: 60
