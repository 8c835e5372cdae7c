# A task-space goal on the RR-bar with elbow friction: the tip of the second link must reach the
# world point (0, 0.8) at T = 2 s with both joints at rest - where the joints end is the
# planner's to choose. The error and its Jacobian go through Pinocchio's frame kinematics.
robot:
  urdf: ../urdf/rr.urdf
  passive: [elbow]
  friction: {elbow: 0.15}
horizon: 2.0
start: {shoulder: [0, 0], elbow: [pi/4, 0]}
goal:
  frame: tip                # a frame of the URDF (link or joint)
  position: [0.0, 0.8, 0.0] # world target [m]
  axes: [x, y]              # the plane the arm moves in; z is not asked for
  rest: all                 # every joint's velocity 0 at T (none | passive | all | [names])
control:
  harmonics: 4
