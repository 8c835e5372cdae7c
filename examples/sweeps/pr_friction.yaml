# The paper's PR-bar (cart-pole) swing-up with friction, over a grid of 10 pendulum goal angles
# x 3 friction coefficients (30 tasks): uaplan batch examples/sweeps/pr_friction.yaml -o sweep
# Along the goal angle each plan starts from the previous one's (continuation).
task: ../pr_friction.yaml
vary:
  goal.pendulum[0]: {from: 1.2, to: 1.9, num: 10}
  robot.friction.pendulum: [0.0, 0.01, 0.02]
combine: grid
continuation: goal.pendulum[0]
