"""How uaplan's cost grows: one end-point map with sensitivities (the work of one iteration's
trial) against RK4 steps, harmonics and degrees of freedom.  Prints tables and writes a PNG.

    python benchmarks/scaling.py [--out benchmarks/scaling.png]
"""

from __future__ import annotations

import argparse
import os
import resource
import time
import tracemalloc

import numpy as np

import uaplan

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

ROBOTS = {
    "PR-bar (n=2)": (os.path.join(ROOT, "urdf", "pr.urdf"), ["pendulum"]),
    "RR-bar (n=2)": (os.path.join(ROOT, "urdf", "rr.urdf"), ["elbow"]),
    "double_pendulum (n=2)": ("example-robot-data:double_pendulum", ["joint2"]),
    "RRR, 2 passive (n=3)": (os.path.join(ROOT, "urdf", "rrr.urdf"), ["elbow", "wrist"]),
    "ur5, 1 passive (n=6)": ("example-robot-data:ur5", ["wrist_1_joint"]),
}


def seconds_per_evaluation(robot: uaplan.Robot, steps: int, harmonics: int, repeats: int = 3,
                           kernel: str = "auto") -> float:
    basis = uaplan.FourierBasis(harmonics, 1.0)
    problem = uaplan.Problem(robot, np.zeros(robot.state_dim) + 0.1, np.zeros(robot.state_dim), basis,
                             settings=uaplan.SolverSettings(steps=steps, kernel=kernel))
    end_point_map = problem.end_point_map()
    lam = np.array(problem.initial)
    best = np.inf
    for _ in range(repeats):
        started = time.perf_counter()
        end_point_map(lam, jacobian=True)
        best = min(best, time.perf_counter() - started)
    return best


def pinocchio_floor(robot: uaplan.Robot, repeats: int = 20000) -> float:
    """Seconds of the three Pinocchio calls behind one RK4 stage with sensitivities, from Python."""
    import pinocchio as pin

    model, data = robot.model, robot.model.createData()
    q, v, a = pin.neutral(model), np.full(model.nv, 0.1), np.full(model.nv, 0.2)
    started = time.perf_counter()
    for _ in range(repeats):
        pin.crba(model, data, q)
        pin.rnea(model, data, q, v, a)
        pin.computeRNEADerivatives(model, data, q, v, a)
    return (time.perf_counter() - started) / repeats


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(HERE, "scaling.png"))
    args = parser.parse_args()
    pr = uaplan.Robot.from_urdf(*ROBOTS["PR-bar (n=2)"])

    kernel = uaplan.Problem(pr, np.zeros(4), np.zeros(4), uaplan.FourierBasis(1, 1.0)).end_point_map().kernel
    print(f"kernel: {kernel}")
    steps = [100, 250, 500, 1000, 2000, 4000]
    by_steps = [seconds_per_evaluation(pr, s, 4) for s in steps]
    print("PR-bar, 4 harmonics: seconds per end-point map with sensitivities")
    for s, t in zip(steps, by_steps):
        print(f"  steps {s:5d}: {t * 1e3:8.1f} ms  ({t / (4 * s) * 1e6:5.1f} us per RK4 stage)")
    python = seconds_per_evaluation(pr, 1000, 4, kernel="python")
    print(f"  python reference kernel, 1000 steps: {python * 1e3:.1f} ms ({python / 4000 * 1e6:.1f} us per stage)")

    harmonics = [2, 4, 8, 16]
    by_harmonics = [seconds_per_evaluation(pr, 1000, h) for h in harmonics]
    print("PR-bar, 1000 steps:")
    for h, t in zip(harmonics, by_harmonics):
        print(f"  harmonics {h:3d} (s = {2 * h + 1:3d}): {t * 1e3:8.1f} ms")

    names = list(ROBOTS)
    by_robot = []
    print("1000 steps, 4 harmonics:")
    for name in names:
        robot = uaplan.Robot.from_urdf(*ROBOTS[name])
        by_robot.append(seconds_per_evaluation(robot, 1000, 4))
        print(f"  {name:24s}: {by_robot[-1] * 1e3:8.1f} ms")

    floor = pinocchio_floor(pr)
    print(f"Pinocchio calls one RK4 stage with sensitivities needs (crba, rnea, computeRNEADerivatives), "
          f"called from Python: {floor * 1e6:.1f} us; the compiled kernel's whole stage: "
          f"{by_steps[3] / 4000 * 1e6:.1f} us ({by_steps[3] / 4000 / floor:.2f}x that floor)")

    print("peak memory of a whole plan against its iterations (PR-bar swing-up, RK4 x 1000):")
    task = uaplan.load_task(os.path.join(ROOT, "examples", "pr_frictionless.yaml")).problem
    for budget in (5, 20, 59):
        tracemalloc.start()
        result = uaplan.plan(task.with_settings(max_iterations=budget))
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(f"  {result.iterations:3d} iterations ({result.status.value:14s}): peak traced {peak / 2**20:5.1f} MiB, "
              f"process peak RSS {rss:6.1f} MiB")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    axes[0].loglog(steps, np.array(by_steps) * 1e3, "o-")
    axes[0].set_xlabel("RK4 steps")
    axes[0].set_ylabel("ms per end-point map + Jacobian")
    axes[1].plot([2 * h + 1 for h in harmonics], np.array(by_harmonics) * 1e3, "o-")
    axes[1].set_xlabel("parameters s (1000 steps)")
    axes[2].barh(names, np.array(by_robot) * 1e3)
    axes[2].set_xlabel("ms (1000 steps, 4 harmonics)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"uaplan cost growth ({kernel} kernel)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"plot written to {args.out}")


if __name__ == "__main__":
    main()
