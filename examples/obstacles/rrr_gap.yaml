# The planar three-link arm (urdf/rrr.urdf, horizontal plane) reaches between two boxes: from
# folded, with its tip below the boxes, to stretched out along x with its wrist and hand in the
# 0.24 m gap between them and its tip beyond it.  The shoulder and the elbow drive; the wrist is
# passive, with the URDF's viscous friction (0.02 N m s/rad), and swings as the arm moves.
#
# The plan without the boxes sweeps the hand through the lower one (-0.08 m).  Planned around
# the boxes at full size from lambda0, the hand cuts into a box's corner and stalls there, where
# the penetration's gradient jumps between the faces; grow_obstacles plans the arm without the
# boxes first, then around boxes grown from a quarter of their size, so that every iterate stays
# outside them.  The penalty keeps a margin of about ln(T / (beta P*)) / beta from a bound: 0.11 m
# at the default beta = 100, more than the 0.098 m the gap leaves a link resting in it, so its
# penalty would stay above the target; beta = 200 needs at most 0.05 m (the plan, near the boxes
# for the last 0.7 s, comes within 0.035 m of the bound).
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
