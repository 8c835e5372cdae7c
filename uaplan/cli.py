"""Command line: ``uaplan solve TASK.yaml --output result.npz``.

Exit status: 0 when the plan converged and the dense re-simulation confirms it, 1 when planning
ran but did not succeed (the result is still written, marked unsuccessful), 2 on bad input (one
message naming the file, key and value; nothing is written).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from typing import Sequence

from . import __version__
from .errors import UaplanError
from .planner import Iteration, plan
from .task import load_task

EXIT_SUCCESS, EXIT_NOT_CONVERGED, EXIT_BAD_INPUT = 0, 1, 2


def get_argument_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="uaplan",
        description="Motion planning for underactuated manipulators with friction inside state bounds.",
    )
    parser.add_argument("--version", action="version", version=f"uaplan {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    solve = sub.add_parser("solve", help="plan the motion of a task file")
    solve.add_argument("task", help="YAML task file")
    solve.add_argument("--output", "-o", help="write the result to this .npz file")
    solve.add_argument("--quiet", "-q", action="store_true", help="print only the closing summary")
    solve.set_defaults(run=solve_command)
    return parser


def _print_progress(iteration: Iteration) -> None:
    print(
        f"iter {iteration.iteration:4d}  |e| {iteration.error_norm:.3e}  "
        f"end-point {iteration.end_point_error:.3e}  penalty {iteration.penalty:.2e}  "
        f"step {iteration.step:.3g}",
        flush=True,
    )


def _write_atomically(result, output: str) -> None:
    """Write the .npz next to its destination, then rename: no half-written file is left."""
    directory = os.path.dirname(os.path.abspath(output))
    fd, tmp = tempfile.mkstemp(suffix=".npz", dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            result.save(f)
        os.replace(tmp, output)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def solve_command(args: argparse.Namespace) -> int:
    if args.output is not None:
        directory = os.path.dirname(os.path.abspath(args.output))
        if not os.path.isdir(directory):
            print(f"uaplan: error: --output {args.output!r}: directory {directory!r} does not exist", file=sys.stderr)
            return EXIT_BAD_INPUT
    task = load_task(args.task)
    problem = task.problem
    if not args.quiet:
        robot = problem.robot
        print(f"robot: {task.urdf}")
        print(f"  active: {', '.join(j.name for j in robot.active_joints)}; "
              f"passive: {', '.join(j.name for j in robot.passive_joints)}")
        print(f"  state: ({', '.join(robot.state_labels)})")
        print(f"  parameters: {problem.parameter_size}, horizon {problem.horizon:g} s, "
              f"{problem.settings.steps} RK4 steps, gamma {problem.settings.gamma:g}", flush=True)
    result = plan(problem, callback=None if args.quiet else _print_progress)
    print(result.summary())
    if args.output is not None:
        _write_atomically(result, args.output)
        print(f"result written to {args.output}")
    return EXIT_SUCCESS if result.success else EXIT_NOT_CONVERGED


def main(argv: Sequence[str] | None = None) -> int:
    parser = get_argument_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except UaplanError as e:
        print(f"uaplan: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("uaplan: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
