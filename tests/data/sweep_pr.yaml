# A dozen tasks for the batch tests: the paper's PR-bar with friction over goal angles x friction.
task: ../../examples/pr_friction.yaml
vary:
  goal.pendulum[0]: {from: 1.4, to: 1.75, num: 4}
  robot.friction.pendulum: [0.0, 0.01, 0.02]
combine: grid
