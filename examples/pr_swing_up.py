"""PR-bar cart-pole swing-up with friction (paper Sec. 4.1) through the Python API: load the task
file, plan, print the verified summary, write the figures and an offline HTML animation.

    python examples/pr_swing_up.py [OUTPUT_DIR]
"""

import os
import sys

import uaplan

HERE = os.path.dirname(os.path.abspath(__file__))


def main(out_dir: str = "pr_swing_up") -> int:
    task = uaplan.load_task(os.path.join(HERE, "pr_friction.yaml"))
    result = uaplan.plan(task.problem, callback=lambda it: print(f"iter {it.iteration:3d}  |e| {it.error_norm:.3e}"))
    print(result.summary())
    for path in uaplan.plot_result(task.problem, result, out_dir):
        print("figure:", path)
    print("animation:", uaplan.export_html(task.problem, result, task.urdf, os.path.join(out_dir, "motion.html")))
    return 0 if result.success else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
