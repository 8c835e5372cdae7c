"""Command line.

    uaplan check TASK.yaml                        validate a task and its model, no planning
    uaplan solve TASK.yaml --output result.npz    plan (--plot DIR, --html FILE, --play, --quiet)
    uaplan plot  TASK.yaml result.npz --out DIR   figures of a plan
    uaplan play  TASK.yaml result.npz             meshcat playback (--html motion.html: offline page)

Exit status: 0 success; 1 the work ran but did not succeed (``solve``: not converged or not
verified, the result is still written and marked unsuccessful; ``check``: a problem found);
2 bad input (one message naming the file, key and value; nothing is written).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
from typing import Sequence

import numpy as np

from . import __version__
from .errors import ModelError, ResultFileError, UaplanError
from .goals import StateGoal
from .planner import Iteration, check_gram_rank, gram_rank, plan
from .result import load_result
from .task import Task, load_task

EXIT_SUCCESS, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2


def get_argument_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="uaplan",
        description="Motion planning for underactuated manipulators with friction inside state bounds.",
    )
    parser.add_argument("--version", action="version", version=f"uaplan {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    check = sub.add_parser("check", help="validate a task file and its model without planning")
    check.add_argument("task", help="YAML task file")
    check.set_defaults(run=check_command)

    solve = sub.add_parser("solve", help="plan the motion of a task file")
    solve.add_argument("task", help="YAML task file")
    solve.add_argument("--output", "-o", help="write the result to this .npz file")
    solve.add_argument("--plot", metavar="DIR", help="also write the figures into DIR")
    solve.add_argument("--html", metavar="FILE", help="also write a self-contained HTML animation")
    solve.add_argument("--play", action="store_true", help="play the motion in meshcat afterwards")
    solve.add_argument("--quiet", "-q", action="store_true", help="print only the closing summary")
    solve.add_argument("--restarts", type=_positive_int, default=1, metavar="K",
                       help="try up to K initial guesses (control.initial, then K-1 seeded random ones) and "
                            "keep the first verified plan (default 1)")
    solve.add_argument("--seed", type=int, default=0, help="seed of the random initial guesses (default 0)")
    solve.set_defaults(run=solve_command)

    plot = sub.add_parser("plot", help="write the figures of a planned motion")
    plot.add_argument("task", help="YAML task file the result was planned for")
    plot.add_argument("result", help="result .npz file")
    plot.add_argument("--out", required=True, metavar="DIR", help="directory for the PNG files")
    plot.set_defaults(run=plot_command)

    play = sub.add_parser("play", help="play a planned motion in meshcat")
    play.add_argument("task", help="YAML task file the result was planned for")
    play.add_argument("result", help="result .npz file")
    play.add_argument("--html", metavar="FILE", help="write a self-contained HTML animation instead")
    play.add_argument("--loops", type=int, default=None, help="play this many times (default: until Ctrl-C)")
    play.set_defaults(run=play_command)
    return parser


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text!r}")
    return value


# ------------------------------------------------------------------------------------------------
class Progress:
    """Per-iteration progress: one line rewritten in place on a terminal, plain lines when piped."""

    def __init__(self, stream=None):
        self.stream = stream or sys.stdout
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()

    def __call__(self, it: Iteration) -> None:
        margin = "" if math.isinf(it.bound_margin) else f"  margin {it.bound_margin:+.4f}"
        line = (
            f"iter {it.iteration:4d}  |e| {it.error_norm:.3e}  end-point {it.end_point_error:.3e}  "
            f"penalty {it.penalty:.2e}{margin}  step {it.step:.3g}"
        )
        if self.live:
            self.stream.write("\r\033[K" + line)
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self.live:
            self.stream.write("\n")
            self.stream.flush()


def _check_output_directory(option: str, path: str) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UaplanError(f"{option} {path!r}: directory {directory!r} does not exist")


def _write_atomically(result, output: str) -> None:
    """Write the .npz next to its destination, then rename: no half-written file is left."""
    fd, tmp = tempfile.mkstemp(suffix=".npz", dir=os.path.dirname(os.path.abspath(output)))
    try:
        with os.fdopen(fd, "wb") as f:
            result.save(f)
        os.replace(tmp, output)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _load_result_for(task: Task, path: str):
    result = load_result(path)
    robot = task.problem.robot
    if result.x.ndim != 2 or result.x.shape[1] != robot.state_dim:
        raise ResultFileError(path, f"holds states of dimension {result.x.shape[1:]}, the task's robot has "
                                    f"{robot.state_dim} ({', '.join(robot.state_labels)})")
    if result.lam.shape != (task.problem.parameter_size,):
        raise ResultFileError(path, f"holds {result.lam.size} control parameters, the task has "
                                    f"{task.problem.parameter_size}")
    return result


def describe(task: Task) -> str:
    """The robot, state layout and bounds of a task, for a terminal."""
    problem = task.problem
    robot = problem.robot
    lines = [f"robot: {task.urdf}", "  joints:"]
    for j in robot.joints:
        role = "passive" if j.passive else "active"
        lines.append(f"    {j.name:16s} {j.kind:10s} {role:8s} friction {robot.damping[j.idx_v]:g}")
    lines.append(f"  gravity: {np.array2string(robot.gravity, precision=4)}")
    lines.append("  state x: " + ", ".join(f"x{i + 1} = {label}" for i, label in enumerate(robot.state_labels)))
    lines.append(f"horizon: {problem.horizon:g} s; basis: {problem.basis!r}; {problem.parameter_size} parameters")
    if isinstance(problem.target, StateGoal):
        lines.append("goal: the state " + np.array2string(problem.goal, precision=4))
    else:
        lines.append(f"goal: {problem.target!r}; rows of e: {', '.join(problem.target.labels)}")
    if problem.bounds:
        for b in problem.bounds:
            lines.append(f"bound: {b.lower:g} <= {b.label} <= {b.upper:g}")
    else:
        lines.append("bounds: none")
    s = problem.settings
    lines.append(f"solver: gamma {s.gamma:g}, tolerance {s.tolerance:g}, {s.integrator} x {s.steps} steps, beta {s.beta:g}, "
                 f"max_iterations {s.max_iterations}, {problem.end_point_map().kernel} kernel"
                 + (f", multiple shooting over {s.segments} segments" if s.segments > 1 else "")
                 + (f", up to {s.refinements} grid refinements" if s.refinements else ""))
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------------
def check_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    problem = task.problem
    print(describe(task))
    trajectory = problem.end_point_map()(problem.initial, jacobian=True)
    if not trajectory.finite:
        print("controllability: the motion for lambda0 is not finite; choose a smaller control.initial")
        return EXIT_FAILURE
    J = problem.target.jacobian(trajectory.final_state) @ trajectory.jacobian  # the goal's rows
    rank, _ = gram_rank(J)
    print(f"Gram matrix (9) along lambda0: rank {rank} of {problem.target.dim}; singular values of J: "
          + ", ".join(f"{v:.3g}" for v in np.linalg.svd(J, compute_uv=False)))
    try:
        check_gram_rank(problem, trajectory.jacobian, trajectory.final_state)
    except ModelError as e:
        print(f"controllability: {e}")
        return EXIT_FAILURE
    print("ok: the task is valid and lambda0 is regular")
    return EXIT_SUCCESS


def solve_command(args: argparse.Namespace) -> int:
    for option in ("output", "html"):
        if getattr(args, option) is not None:
            _check_output_directory(f"--{option}", getattr(args, option))
    task = load_task(args.task)
    problem = task.problem
    progress = None
    if not args.quiet:
        print(describe(task), flush=True)
        progress = Progress()
    def on_attempt(attempt: int, result) -> None:
        if progress is not None:
            progress.close()
        if args.restarts > 1 and not args.quiet:
            print(f"initial guess {attempt} of {args.restarts}: {result.message}", flush=True)

    def on_refine(steps: int, result) -> None:
        if progress is not None:
            progress.close()
            print(f"the plan misses the dense re-simulation by {result.verification.terminal_error:.2e}"
                  f"{'' if result.verification.bounds_held else ' or crosses a bound'}: "
                  f"grid refined to {steps} steps", flush=True)

    result = plan(problem, callback=progress, restarts=args.restarts, seed=args.seed, on_attempt=on_attempt,
                  on_refine=on_refine)
    print(result.summary())
    if args.output is not None:
        _write_atomically(result, args.output)
        print(f"result written to {args.output}")
    if args.plot is not None:
        from .plots import plot_result

        for path in plot_result(problem, result, args.plot):
            print(f"figure written to {path}")
    if args.html is not None:
        from .playback import export_html

        print(f"animation written to {export_html(problem, result, task.urdf, args.html)}")
    if args.play:
        from .playback import play

        play(problem, result, task.urdf)
    return EXIT_SUCCESS if result.success else EXIT_FAILURE


def plot_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    result = _load_result_for(task, args.result)
    from .plots import plot_result

    for path in plot_result(task.problem, result, args.out):
        print(f"figure written to {path}")
    return EXIT_SUCCESS


def play_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    result = _load_result_for(task, args.result)
    from .playback import export_html, play

    if args.html is not None:
        _check_output_directory("--html", args.html)
        print(f"animation written to {export_html(task.problem, result, task.urdf, args.html)}")
    else:
        play(task.problem, result, task.urdf, loops=args.loops)
    return EXIT_SUCCESS


def main(argv: Sequence[str] | None = None) -> int:
    parser = get_argument_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except UaplanError as e:
        print(f"uaplan: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("\nuaplan: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into a reader that stopped (| head): not an error of ours
        sys.stdout = open(os.devnull, "w")
        return EXIT_SUCCESS


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
