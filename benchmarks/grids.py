"""How a task's plan depends on its grid: the task pinned to each of several grids, planned from lambda0.

    python benchmarks/grids.py examples/acrobot_swing_up.yaml --grids 160,400,600,914
    python benchmarks/grids.py examples/obstacles/rr_post.yaml --grids 40,60,80,120 --max-iterations 300

A grid is ``STEPS`` (single shooting) or ``STEPSxSEGMENTS``; the integrator is the task's own (rk8
where it names no discretization key), the grid pinned: never checked or grown while it iterates,
and obstacles grown only where the task names ``grow_obstacles``.  Each row is one plan with the
task's other settings: its status, the iterations it took in all (obstacle-growth stages
included), the grid it ended on (after any refinement by the dense re-simulation's verdict), the
wall time and the re-simulated terminal error against the tolerance.  It is the measurement behind
"the tuned grid" of ``benchmarks/examples.py --defaults``: where neighbouring grids converge on
different paths, or not at all, a task's hand-tuned grid is one good point of a rugged landscape.
Timings are shown here, never asserted in tests.
"""

from __future__ import annotations

import argparse
import os
import time

import uaplan


def grid(text: str) -> tuple[int, int]:
    """``"600"`` -> (600, 1), ``"40x4"`` -> (40, 4)."""
    steps, _, segments = text.strip().partition("x")
    try:
        value = (int(steps), int(segments or 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"grid {text!r}: expected STEPS or STEPSxSEGMENTS, e.g. 600 or 40x4")
    if not (1 <= value[1] <= value[0] <= uaplan.limits.STEPS):
        raise argparse.ArgumentTypeError(f"grid {text!r}: need 1 <= segments <= steps <= {uaplan.limits.STEPS}")
    return value


def label(steps: int, segments: int) -> str:
    """(600, 1) -> ``"600"``, (40, 4) -> ``"40x4"``: the inverse of :func:`grid`."""
    return f"{steps}" + (f"x{segments}" if segments > 1 else "")


def iterations(text: str) -> int:
    """A cap on the iterations, 1 to ``uaplan.limits.ITERATIONS``."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"max iterations {text!r}: expected an integer")
    if not 1 <= value <= uaplan.limits.ITERATIONS:
        raise argparse.ArgumentTypeError(f"max iterations {text!r}: need 1 to {uaplan.limits.ITERATIONS}")
    return value


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task", help="a task file")
    parser.add_argument("--grids", required=True, type=lambda s: [grid(g) for g in s.split(",")],
                        help="comma-separated grids, e.g. 40,60,80x4")
    parser.add_argument("--max-iterations", type=iterations, default=None,
                        help="cap on the iterations of each plan (default: the task's)")
    args = parser.parse_args()
    try:
        task = uaplan.load_task(args.task)
    except uaplan.UaplanError as error:
        parser.error(str(error))
    settings = task.problem.settings
    integrator = settings.integrator
    print(f"{os.path.basename(args.task)}: {integrator}, tolerance {settings.tolerance:g}, from lambda0")
    header = f"{'grid':>9s} {'status':15s} {'iter':>5s} {'final grid':>11s} {'time [s]':>9s} {'error/tol':>10s}"
    print(header)
    print("-" * len(header))
    for steps, segments in args.grids:
        changes = {"steps": steps, "segments": segments, "integrator": integrator, "automatic": False}
        if args.max_iterations is not None:
            changes["max_iterations"] = args.max_iterations
        name = label(steps, segments)
        try:
            problem = task.problem.with_settings(**changes)
        except uaplan.UaplanError as error:  # e.g. beyond the grid-table limit
            print(f"{name:>9s} refused: {error}", flush=True)
            continue
        started = time.perf_counter()
        result = uaplan.plan(problem)
        elapsed = time.perf_counter() - started
        final = result.problem.settings
        ratio = result.verification.terminal_error / settings.tolerance
        print(f"{name:>9s} {result.status.value:15s} {result.total_iterations:5d} "
              f"{label(final.steps, final.segments):>11s} {elapsed:9.3f} "
              f"{ratio:10.3g}", flush=True)


if __name__ == "__main__":
    main()
