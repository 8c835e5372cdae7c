"""Command line.

    uaplan check TASK.yaml                        validate a task and its model, no planning
    uaplan solve TASK.yaml --output result.npz    plan (--plot DIR, --html FILE, --play, --quiet)
    uaplan plot  TASK.yaml result.npz --out DIR   figures of a plan
    uaplan play  TASK.yaml result.npz             meshcat playback (--html motion.html: offline page)
    uaplan track TASK.yaml result.npz -o gains.npz   feedback gains (--trials N: closed-loop check)
    uaplan export TASK.yaml result.npz -o plan.csv   samples for other tools (--format csv|json)

Exit status: 0 success; 1 the work ran but did not succeed (``solve``: not converged or not
verified, the result is still written and marked unsuccessful; ``check``: a problem found);
2 bad input (one message naming the file, key and value; nothing is written); 130 interrupted
(Ctrl-C), 143 terminated (SIGTERM): the previous output files are left as they were.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import signal
import sys
import threading
from typing import TYPE_CHECKING, NoReturn, Sequence

from . import __version__
from . import limits
from .errors import BatchError, ModelError, OutputError, ResultFileError, UaplanError, shorten
from .outputs import check_output_directory, check_output_file, write_atomically

if TYPE_CHECKING:
    from .iteration import Iteration
    from .task import Task

# Nothing heavy is imported here: numpy, Pinocchio, the planner and the task loader are imported
# by the commands that use them (docs/contributing.md, "Imports"); ``uaplan --help`` and a bad
# argument cost the interpreter and argparse only.

EXIT_SUCCESS, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2
#: Exit status after Ctrl-C (128 + SIGINT) and after SIGTERM (128 + SIGTERM).
EXIT_INTERRUPTED, EXIT_TERMINATED = 130, 143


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
    solve.add_argument("--restarts", type=_count("restarts", 1, limits.RESTARTS), default=1, metavar="K",
                       help="try up to K initial guesses (control.initial, then K-1 seeded random ones) and "
                            f"keep the first verified plan (default 1, at most {limits.RESTARTS})")
    solve.add_argument("--seed", type=_count("seed", 0, limits.SEED), default=0,
                       help=f"seed of the random initial guesses, 0 to {limits.SEED} (default 0)")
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
    play.add_argument("--loops", type=_count("loops", 1, LOOPS), default=None,
                      help=f"play this many times, at most {LOOPS} (default: until Ctrl-C)")
    play.set_defaults(run=play_command)

    track = sub.add_parser("track", help="feedback gains along a planned motion, and a closed-loop check of them "
                                         "under model error")
    track.add_argument("task", help="YAML task file the result was planned for (its tracking: section)")
    track.add_argument("result", help="result .npz file")
    track.add_argument("--output", "-o", help="write the gains to this .npz file")
    track.add_argument("--rate", type=_number("rate", 1.0, limits.CONTROL_RATE), default=None,
                       help="control rate [Hz] (default: the task's tracking.rate, 1000)")
    track.add_argument("--input", choices=("torque", "acceleration"), default=None,
                       help="what the gains act on (default: the task's tracking.input, torque)")
    track.add_argument("--trials", type=_count("trials", 0, limits.TRIALS), default=0,
                       help=f"Monte-Carlo trials of the true robot, closed and open loop (default 0, at most "
                            f"{limits.TRIALS})")
    track.add_argument("--mass-error", type=_number("mass-error", 0.0, 0.9), default=0.05,
                       help="each link's mass and inertia off by up to this fraction (default 0.05)")
    track.add_argument("--friction-error", type=_number("friction-error", 0.0, 0.9), default=0.1,
                       help="each joint's friction off by up to this fraction (default 0.1)")
    track.add_argument("--start-error", type=_number("start-error", 0.0, 10.0), default=0.01,
                       help="each start state entry off by up to this (default 0.01)")
    track.add_argument("--seed", type=_count("seed", 0, limits.SEED), default=0, help="seed of the trials")
    track.add_argument("--plot", metavar="DIR", help="write the trials' funnel plot (tracking.png) into DIR")
    track.add_argument("--html", metavar="FILE", help="write an HTML animation of the plan with the median "
                                                      "closed-loop trial beside it (needs --trials)")
    track.add_argument("--identify", action="store_true",
                       help="with --trials: run each robot again after identifying its masses and friction from "
                            "its closed-loop run and replanning (a third row, 'identified')")
    track.add_argument("--log", metavar="FILE", help="write the first closed-loop trial as a run log (CSV, the "
                                                     "columns of uaplan export; needs --trials), for uaplan identify")
    track.set_defaults(run=track_command)

    identify = sub.add_parser("identify", help="fit the link masses and the joint friction to a run's log and "
                                               "write the task for the identified robot")
    identify.add_argument("task", help="YAML task file of the run")
    identify.add_argument("log", help="the run's log: CSV with the columns of uaplan export (t, <joint>.q, "
                                      "<joint>.dq, <joint>.tau; the torque held to the next row)")
    identify.add_argument("--result", help="the result the robot ran: the new task starts from its plan "
                                           "(recommended: replanned from it the motion stays close)")
    identify.add_argument("--output", "-o", required=True, help="the task file to write (YAML)")
    identify.set_defaults(run=identify_command)

    export = sub.add_parser("export", help="write a planned motion's samples for other tools")
    export.add_argument("task", help="YAML task file the result was planned for")
    export.add_argument("result", help="result .npz file")
    export.add_argument("--output", "-o", required=True, help="the CSV or JSON file to write")
    export.add_argument("--format", choices=("csv", "json"), default=None,
                        help="csv or json (default: from the output's extension, else csv)")
    export.add_argument("--rate", type=_number("rate", 1.0, limits.CONTROL_RATE), default=100.0,
                        help="samples per second (default 100)")
    export.add_argument("--gains", metavar="GAINS", help="include the gains of this file (from uaplan track)")
    export.set_defaults(run=export_command)

    batch = sub.add_parser("batch", help="plan every task of a sweep file (locally or on a Dask cluster)")
    batch.add_argument("sweep", help="YAML sweep file: a base task and the keys to vary")
    batch.add_argument("--output", "-o", required=True, metavar="DIR",
                       help="directory of the results: task-NNNN.npz, manifest.csv, summary.png")
    batch.add_argument("--workers", "-j", type=_count("workers", 1, limits.WORKERS), default=None, metavar="N",
                       help=f"local worker processes (default: the number of cores, at most {limits.WORKERS})")
    batch.add_argument("--scheduler", metavar="ADDRESS",
                       help="run on a Dask cluster: its scheduler's address, e.g. tcp://127.0.0.1:8786 "
                            "(pip install 'uaplan[dask]')")
    batch.add_argument("--resume", action="store_true",
                       help="complete the batch in DIR: plan only the tasks not done")
    batch.add_argument("--restarts", type=_count("restarts", 1, limits.RESTARTS), default=1, metavar="K",
                       help="initial guesses per task when it starts from its own lambda0 (default 1)")
    batch.add_argument("--seed", type=_count("seed", 0, limits.SEED), default=0,
                       help="seed of the random initial guesses (default 0)")
    batch.add_argument("--parquet", action="store_true",
                       help="also write manifest.parquet (pip install 'uaplan[parquet]')")
    batch.add_argument("--no-plot", action="store_true", help="do not write summary.png")
    batch.add_argument("--quiet", "-q", action="store_true", help="print only the closing summary")
    batch.set_defaults(run=batch_command)
    return parser


def _number(name: str, low: float, high: float):
    """An argparse type: a finite number in [low, high]."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and low <= value <= high):
            raise argparse.ArgumentTypeError(f"must be a number in [{low:g}, {high:g}], got {shorten(text)}")
        return value

    parse.__name__ = name
    return parse


#: Most playback loops.
LOOPS = 1_000_000


def _count(name: str, low: int, high: int):
    """An argparse type: an integer in [low, high] (argparse exits 2 with the message otherwise)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = None
        if value is None or not low <= value <= high:
            what = "a positive integer" if low == 1 else f"an integer >= {low}"
            raise argparse.ArgumentTypeError(f"must be {what} of at most {high}, got {shorten(text)}")
        return value

    parse.__name__ = name
    return parse


# ------------------------------------------------------------------------------------------------
class Progress:
    """Per-iteration progress: one line rewritten in place on a terminal, plain lines when piped,
    and a line where the run changes course (a new initial guess, a refined grid, the hand-over
    from multiple to single shooting) - all from the planner's one callback.

    Args:
        stream: Where to write (default standard output).
        restarts: The initial guesses the run may try, for "initial guess k of K".
        free_horizon: Whether the horizon is free (each line then shows the iterate's T).
        stages: The obstacle-growth stages (``SolverSettings.obstacle_stages``), for "stage k of
            N" (:mod:`uaplan.obstacle_growth`).
    """

    def __init__(self, stream=None, restarts: int = 1, free_horizon: bool = False, stages: int = 0):
        self.stream = stream or sys.stdout
        self.stages = stages
        self._stage = 0
        self.free_horizon = free_horizon
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.restarts = restarts
        self._open = False  # a live line waits for its newline
        self._phase: str | None = None
        self._attempt, self._refinement = 1, 0
        self._steps: int | None = None  # the grid of the last report
        self._branch = 0  # which of two plans side by side the last report was from
        self._extra = 0  # the easier tasks tried as guesses so far (restarts.easier_tasks)

    def __call__(self, it: Iteration) -> None:
        from .iteration import EASIER

        easier = next((end for end in EASIER if it.phase.endswith(end)), None)
        if it.attempt != self._attempt:
            if easier is not None:
                self._extra += 1
                self._note(f"initial guess {it.attempt}: the first plan stalled, so the task{easier.lstrip(',')} "
                           "first, then the task itself from that plan")
            else:
                self._note(f"initial guess {it.attempt} of {self.restarts + self._extra} (the previous one gave no "
                           "verified plan)")
            self._attempt, self._refinement, self._phase, self._stage = it.attempt, 0, None, 0
            self._branch = 0
        elif self._phase is not None and easier is None and self._phase.endswith(EASIER):
            self._note(f"the plan of the task{self._phase.split(',', 1)[1]} converged: the task itself from it")
            self._phase, self._steps, self._refinement = None, None, 0
        if it.branch != self._branch and it.stage == 0:
            from .obstacle_growth import WAYS

            self._note(f"obstacle growth: plan {it.branch} without the obstacles, {WAYS[it.branch - 1]}"
                       + (" (stage 1 starts from each plan, step for step: the first to converge goes on)"
                          if it.branch == 1 else ""))
            self._branch, self._phase, self._steps = it.branch, None, None
        elif it.stage != self._stage:
            from .obstacle_growth import stage_label

            self._note(f"obstacle growth: stage {it.stage} of {self.stages}, {stage_label(it.stage, self.stages)}"
                       + (", from plans 1 and 2 in turn" if it.branch else ""))
            self._stage, self._refinement, self._phase, self._steps = it.stage, it.refinement, None, None
            self._branch = it.branch
        elif it.refinement != self._refinement:
            self._note(f"the plan missed the dense re-simulation: grid refined to {it.steps} steps")
            self._refinement = it.refinement
        elif it.steps != self._steps and self._steps is not None:
            self._note(f"the automatic grid is too coarse for the motion: refined to {it.steps} steps")
        elif it.restart and self._phase is not None and it.phase != self._phase:
            self._note(f"{self._phase} gave up after {it.iteration} iterations: {it.phase} from lambda0")
        elif it.phase == "optimization" and self._phase != "optimization":
            self._note("a plan is found: the objective now descends among the plans")
        self._phase, self._steps = it.phase, it.steps
        margin = "" if math.isinf(it.bound_margin) else f"  margin {it.bound_margin:+.4f}"
        line = ("" if not it.branch else f"plan {it.branch}  ") + (
            f"iter {it.iteration:4d}  |e| {it.error_norm:.3e}  end-point {it.end_point_error:.3e}  "
            f"penalty {it.penalty:.2e}{margin}  step {it.step:.3g}"
        )
        if self.free_horizon:
            line += f"  T {it.horizon:.6g}"
        if not math.isnan(it.cost):
            line += f"  cost {it.cost:.6g}" + ("" if math.isnan(it.optimality) else f"  optimality {it.optimality:.1e}")
        if self.live:
            self.stream.write("\r\033[K" + line)
            self._open = True
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def _note(self, text: str) -> None:
        self.close()
        self.stream.write(text + "\n")

    def close(self) -> None:
        if self.live and self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = False


def load_task(path: str) -> "Task":
    from .task import load_task

    return load_task(path)


def _inputs(task: Task, *others: str) -> list[str]:
    """The files a command reads: its task file, the URDF (when it is a file), and ``others``."""
    from .robot import EXAMPLE_ROBOT_DATA_PREFIX

    paths = [task.path or "", *others]
    if not task.urdf.startswith(EXAMPLE_ROBOT_DATA_PREFIX):
        paths.append(task.urdf)
    return [p for p in paths if p]


def _load_result_for(task: Task, path: str):
    """The result file, refused unless it was planned for this task and holds a finite motion."""
    import numpy as np

    from .result import load_result

    result = load_result(path)
    problem = task.problem
    robot = problem.robot
    if result.x.shape[1] != robot.state_dim:
        raise ResultFileError(path, f"holds states of dimension {result.x.shape[1:]}, the task's robot has "
                                    f"{robot.state_dim} ({', '.join(robot.state_labels)})")
    if result.task_hash != problem.fingerprint():
        raise ResultFileError(path, f"was planned for another task (its task hash {result.task_hash[:12]}... is "
                                    f"not {problem.fingerprint()[:12]}... of {task.path}): robot, start, goal, "
                                    "horizon, basis or bounds differ")
    if result.lam.shape != (problem.parameter_size,) or result.u.shape[1] != robot.m:
        raise ResultFileError(path, f"holds {result.lam.size} control parameters for {result.u.shape[1]} controls, "
                                    f"the task has {problem.parameter_size} for {robot.m}")
    if not np.all(np.isfinite(result.x)):
        raise ResultFileError(path, "holds states that are not finite (the plan diverged): there is no motion to show")
    return result


def describe(task: Task) -> str:
    """The robot, state layout and bounds of a task, for a terminal."""
    import numpy as np

    from .discretization import describe as describe_discretization

    problem = task.problem
    robot = problem.robot
    lines = [f"robot: {task.urdf}", "  joints:"]
    for j in robot.joints:
        role = "passive" if j.passive else "active"
        lines.append(f"    {j.name:16s} {j.kind:10s} {role:8s} friction {robot.damping[j.idx_v]:g}")
    for name, value in robot.locked.items():
        lines.append(f"    {name:16s} locked at {value:g}")
    for follower, leader in robot.mimic_joints.items():
        lines.append(f"  note: {follower} mimics {leader} in the URDF; uaplan plans it as a joint of its own (the "
                     f"kernels have no coupled joints): robot.locked: {{{follower}: VALUE}} holds it instead")
    lines.append(f"  gravity: {np.array2string(robot.gravity, precision=4)}")
    lines.append("  state x: " + ", ".join(f"x{i + 1} = {label}" for i, label in enumerate(robot.state_labels)))
    if problem.free_horizon is None:
        lines.append(f"horizon: {problem.horizon:g} s; basis: {problem.basis!r}; {problem.parameter_size} parameters")
    else:
        lines.append(f"horizon: {problem.free_horizon.describe()}, from {problem.initial_horizon:g} s (the basis "
                     f"scaled with it); basis: {problem.basis!r}; {problem.parameter_size} parameters and T")
    lines.append(f"goal: {problem.target.describe()}")
    if task.scene is not None:
        scene = task.scene
        lines.append(f"collision geometry: {', '.join(scene.collision_links) or 'none'}")
        for o in scene.obstacles:
            lines.append(f"obstacle: {o!r}")
    if problem.bounds:
        for b in problem.bounds:
            for label, lower, upper in zip(b.labels, *b.limits):
                lines.append(f"bound: {lower:g} <= {label} <= {upper:g}")
    else:
        lines.append("bounds: none")
    objective = problem.objective
    lines.append("objective: none (the first plan found)" if objective is None else
                 f"objective: minimize {objective.describe()} (optimality tolerance "
                 f"{problem.settings.optimality_tolerance:g})")
    s = problem.settings
    beta = f"beta {problem.beta:g}" + ("" if s.beta is not None else
                                        " (automatic)" if problem.beta_note is None else " (from the bounds)")
    lines.append(f"solver: gamma {s.gamma:g}, tolerance {s.tolerance:g}, {beta}, "
                 f"max_iterations {s.max_iterations}, {problem.end_point_map().kernel} kernel"
                 + (f", up to {s.refinements} grid refinements" if s.refinements else ""))
    if problem.beta_note is not None:
        lines.append(f"note: {problem.beta_note}")
    if s.obstacle_stages:
        from .obstacle_growth import growing, side_by_side

        if growing(problem):
            lines.append(f"obstacle growth: {s.obstacle_stages} stages, from the plan without the obstacles"
                         + (" (automatic: no solver.grow_obstacles given)" if s.grow_obstacles is None else "")
                         + ("; two plans without them, by multiple and by single shooting, start stage 1 side by "
                            "side, and the first there to converge goes on" if side_by_side(s) else ""))
        elif s.grow_obstacles:  # (uaplan's own choice needs no word where there is nothing to grow)
            lines.append(f"obstacle growth: {s.grow_obstacles} stages asked for, but no clearance bound has "
                         "obstacles to grow")
    lines.append("discretization: " + describe_discretization(s)
                 + (" - no discretization key given: uaplan starts here and refines the grid as the motion "
                    "demands" if s.automatic else ""))
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------------
def check_command(args: argparse.Namespace) -> int:
    import numpy as np

    from .controllability import check_gram_rank, gram_rank

    from .kernel import describe as kernel, warn_once

    task = load_task(args.task)
    problem = task.problem
    print(describe(task))
    print(f"kernel: {kernel()}")
    warn_once(sys.stderr)
    from .planner import STIFF_GROWTH, STIFF_REFINEMENTS

    reach = getattr(problem.target, "reach", None)
    reached = reach(problem.start) if reach is not None else None
    if reached is not None and reached[0] > reached[1] * (1 + 1e-9):
        goal = problem.target
        print(f"goal: the point of {goal.frame} at {goal.position.tolist()} is out of reach: on its axes "
              f"({goal.axes}) it is {reached[0]:.4g} m from the chain's first joint, and the links reach at most "
              f"{reached[1]:.4g} m in any posture")
        return EXIT_FAILURE

    lam0 = np.asarray(problem.initial, float)
    trajectory = problem.end_point_map()(lam0, jacobian=True)
    grid = problem  # on an automatic grid refined as the planner would for a stiff model
    for _ in range(STIFF_REFINEMENTS if problem.settings.automatic and not trajectory.finite else 0):
        try:
            grid = grid.with_settings(steps=math.ceil(STIFF_GROWTH * grid.settings.steps), automatic=True)
        except UaplanError:
            break
        trajectory = grid.end_point_map()(lam0, jacobian=True)
        if trajectory.finite:
            print(f"note: lambda0's motion is not finite on {problem.settings.steps} steps but is on "
                  f"{grid.settings.steps}: a stiff model (e.g. a damped joint of small inertia); the planner "
                  "refines the grid so before it starts")
            break
    if not trajectory.finite:
        if problem.settings.automatic:
            print(f"controllability: the motion for lambda0 is not finite, also on {grid.settings.steps} steps; "
                  "choose a smaller control.initial")
        else:
            print(f"controllability: the motion for lambda0 is not finite on {problem.settings.steps} steps; a "
                  "stiff model needs more solver.steps (or name no discretization key), else choose a smaller "
                  "control.initial")
        return EXIT_FAILURE
    problem = grid
    assert trajectory.jacobian is not None  # asked for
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
    import numpy as np

    from .restarts import plan

    task = load_task(args.task)
    problem = task.problem
    inputs = _inputs(task)
    # every output is checked before any work: a refused one leaves nothing written
    output = None if args.output is None else check_output_file("--output", args.output, inputs)
    html = None if args.html is None else check_output_file("--html", args.html, inputs)
    if output is not None and html is not None and output == html:
        raise OutputError("--html", args.html, "is also the --output file")
    if args.plot is not None:
        from .plots import FIGURES

        figures = check_output_directory("--plot", args.plot, FIGURES, inputs)
        if output is not None and os.path.dirname(output) == figures and os.path.basename(output) in FIGURES:
            raise OutputError("--output", args.output, "is one of the figures --plot writes")
    if args.html is not None or args.play:
        from .playback import geometry_models

        geometry_models(task.urdf)  # a missing mesh is refused now, not after the plan is written
    from .kernel import describe as kernel, warn_once

    warn_once(sys.stderr)
    progress = None
    if not args.quiet:
        print(describe(task), flush=True)
        print(f"kernel: {kernel()}", flush=True)
        progress = Progress(restarts=args.restarts, free_horizon=problem.free_horizon is not None,
                            stages=problem.settings.obstacle_stages)
    result = plan(problem, callback=progress, restarts=args.restarts, seed=args.seed)
    if progress is not None:
        progress.close()
    print(result.summary())
    if output is not None:
        write_atomically(output, result.save)
        print(f"result written to {args.output}")
    drawable = bool(np.all(np.isfinite(result.x)))
    if not drawable and (args.plot is not None or args.html is not None or args.play):
        print("the motion is not finite: no figures or animation", flush=True)
    if args.plot is not None and drawable:
        from .plots import plot_result

        for path in plot_result(problem, result, args.plot, scene=task.scene):
            print(f"figure written to {path}")
    if args.html is not None and drawable:
        from .playback import export_html

        print(f"animation written to {export_html(problem, result, task.urdf, args.html, scene=task.scene)}")
    if args.play and drawable:
        from .playback import play

        play(problem, result, task.urdf, scene=task.scene)
    return EXIT_SUCCESS if result.success else EXIT_FAILURE


def plot_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    from .plots import FIGURES, plot_result

    check_output_directory("--out", args.out, FIGURES, _inputs(task, args.result))
    result = _load_result_for(task, args.result)
    for path in plot_result(task.problem, result, args.out, scene=task.scene):
        print(f"figure written to {path}")
    return EXIT_SUCCESS


def play_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    if args.html is not None:
        check_output_file("--html", args.html, _inputs(task, args.result))
    result = _load_result_for(task, args.result)
    from .playback import export_html, play

    if args.html is not None:
        print(f"animation written to {export_html(task.problem, result, task.urdf, args.html, scene=task.scene)}")
    else:
        play(task.problem, result, task.urdf, loops=args.loops, scene=task.scene)
    return EXIT_SUCCESS


def track_command(args: argparse.Namespace) -> int:
    import numpy as np

    task = load_task(args.task)
    inputs = _inputs(task, args.result)
    output = None if args.output is None else check_output_file("--output", args.output, inputs)
    if args.plot is not None:
        check_output_directory("--plot", args.plot, ("tracking.png",), inputs)
    for option, value, what in (("--log", args.log, "writes a closed-loop trial"),
                                ("--identify", args.identify or None, "runs the trials again"),
                                ("--html", args.html, "shows a closed-loop trial")):
        if value is not None and not args.trials:
            raise OutputError(option, value, f"{what}: give --trials N")
    log = None if args.log is None else check_output_file("--log", args.log, inputs)
    if args.html is not None:
        check_output_file("--html", args.html, inputs)
        from .playback import geometry_models

        geometry_models(task.urdf)  # a missing mesh is refused now, not after the trials
    result = _load_result_for(task, args.result)
    from .tracking import tracking_gains

    settings = task.tracking
    rate = settings.rate if args.rate is None else args.rate
    kind = settings.input if args.input is None else args.input
    gains = tracking_gains(task.problem, result, rate=rate, weights=settings.weights, input=kind)
    w = settings.weights
    what = "the actuator torques" if kind == "torque" else "the active accelerations"
    print(f"gains: time-varying LQR on {what} at {rate:g} Hz, {len(gains.t)} ticks "
          f"(Q {w.state}, R {w.control}, Q_f {w.final})")
    if output is not None:
        print(f"gains written to {gains.save(output)}")
    if args.trials:
        from .closed_loop import ModelUncertainty, simulate_closed_loop

        error = ModelUncertainty(args.mass_error, args.friction_error, args.start_error)
        live = sys.stdout.isatty()

        def progress(done: int, total: int) -> None:
            if live:
                sys.stdout.write(f"\r\033[Ktrial runs {done}/{total}")
                sys.stdout.flush()
            elif done == total or done % max(1, total // 10) == 0:
                print(f"trial runs {done}/{total}", flush=True)

        trials = simulate_closed_loop(task.problem, result, gains, trials=args.trials, error=error, rate=rate,
                                      seed=args.seed, progress=progress, identify=args.identify,
                                      weights=settings.weights)
        if live:
            print()
        print(trials.table(problem=task.problem))
        if log is not None:
            from .export import write_run

            first = trials.closed_loop[0]
            print(f"run log written to {write_run(log, task.problem.robot, first.t, first.x, first.tau)} "
                  f"(closed-loop trial 0, terminal error {first.terminal_error:.3g})")
        if args.plot is not None:
            from .plots import plot_trials

            print(f"figure written to {plot_trials(task.problem, gains, trials, args.plot)}")
        if args.html is not None:
            from .playback import export_html

            errors = [trial.terminal_error for trial in trials.closed_loop]
            median = trials.closed_loop[int(np.argsort(errors)[len(errors) // 2])]
            written = export_html(task.problem, result, task.urdf, args.html, median, scene=task.scene)
            print(f"animation written to {written} "
                  f"(the plan and, in blue, the closed-loop trial of median terminal error "
                  f"{median.terminal_error:.3g})")
    return EXIT_SUCCESS


def identify_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    inputs = _inputs(task, args.log, *([args.result] if args.result else []))
    output = check_output_file("--output", args.output, inputs)
    result = None if args.result is None else _load_result_for(task, args.result)
    from .export import read_run
    from .identification import identify
    from .outputs import write_text_atomically
    from .task import rewritten_task

    fit = identify(task.problem.robot, *read_run(args.log, task.problem.robot))
    print(fit.table())
    text = rewritten_task(task.path or args.task, output, fit.task_keys(task.problem.robot),
                          None if result is None else result.lam, None if result is None else float(result.t[-1]))
    print(f"task written to {write_text_atomically(output, text)}"
          + ("" if result is None else " (control.initial: the plan of the result)"))
    return EXIT_SUCCESS


def export_command(args: argparse.Namespace) -> int:
    task = load_task(args.task)
    inputs = _inputs(task, args.result, *([args.gains] if args.gains else []))
    output = check_output_file("--output", args.output, inputs)
    fmt = args.format or ("json" if output.lower().endswith(".json") else "csv")
    result = _load_result_for(task, args.result)
    gains = None
    if args.gains is not None:
        from .tracking import load_gains

        gains = load_gains(args.gains, task.problem)
    from .export import write

    print(f"{fmt.upper()} written to {write(task.problem, result, output, fmt, args.rate, gains)}")
    return EXIT_SUCCESS


class BatchProgress:
    """A batch's progress: a bar with the tasks done, the failures and the time left, rewritten in
    place on a terminal; a line every twentieth of the sweep when piped."""

    WIDTH = 30

    def __init__(self, total: int, stream=None):
        self.stream = stream or sys.stdout
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.total = total
        self._start_done: int | None = None
        self._last = -1

    def __call__(self, table, elapsed: float) -> None:
        done = table.done
        if self._start_done is None:  # a resumed batch: the rate counts only this run's tasks
            self._start_done = done - 1
        failed = done - table.succeeded
        planned = done - self._start_done
        left = (self.total - done) * elapsed / max(planned, 1)
        filled = int(self.WIDTH * done / max(self.total, 1))
        line = (f"[{'#' * filled}{'.' * (self.WIDTH - filled)}] {done}/{self.total} tasks, {failed} failed, "
                f"{elapsed:.0f} s, about {left:.0f} s left")
        if self.live:
            self.stream.write("\r\033[K" + line)
        elif done == self.total or done * 20 // max(self.total, 1) != self._last:
            self.stream.write(line + "\n")
        self._last = done * 20 // max(self.total, 1)
        self.stream.flush()

    def close(self) -> None:
        if self.live:
            self.stream.write("\n")
            self.stream.flush()


def batch_command(args: argparse.Namespace) -> int:
    from .batches import batch
    from .sweep import load_sweep

    sweep = load_sweep(args.sweep)
    progress = None if args.quiet else BatchProgress(len(sweep))
    if not args.quiet:
        keys = ", ".join(f"{k} ({len(v)})" for k, v in zip(sweep.keys, sweep.values))
        chains = sweep.chains()
        start = (f"continuation along {sweep.continuation}: {len(chains)} chains"
                 if sweep.continuation else "cold starts")
        where = f"Dask scheduler {args.scheduler}" if args.scheduler else "local workers"
        print(f"sweep {args.sweep}: {len(sweep)} tasks over {keys}, {sweep.combine}; {start}; {where}", flush=True)
    try:
        table = batch(sweep, args.output, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                      restarts=args.restarts, seed=args.seed, parquet=args.parquet, plot=not args.no_plot,
                      progress=progress)
    except BatchError as e:
        if e.table is None:  # nothing was planned nor written
            print(f"uaplan: {e}", file=sys.stderr)
            return EXIT_FAILURE
        table = e.table
    finally:
        if progress is not None:
            progress.close()
    failed = table.done - table.succeeded
    print(f"tasks: {len(table)}, verified: {table.succeeded}, failed: {failed}, pending: {table.pending}")
    print(f"manifest written to {os.path.join(args.output, 'manifest.csv')}")
    if table.interrupted:
        print(f"uaplan: {table.interrupted}: uaplan batch {args.sweep} --output {args.output} --resume",
              file=sys.stderr)
    return EXIT_SUCCESS if table.succeeded == len(table) else EXIT_FAILURE


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the program is so that every ``finally`` runs (temporary files are
    removed, the meshcat server is stopped) before the command exits with 143."""


def _terminate(signum, frame):
    raise Terminated()


def main(argv: Sequence[str] | None = None) -> int:
    parser = get_argument_parser()
    args = parser.parse_args(argv)
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        return args.run(args)
    except UaplanError as e:
        print(f"uaplan: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Terminated:
        print("\nuaplan: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print("\nuaplan: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # output piped into a reader that stopped (| head): not an error of ours
        sys.stdout = open(os.devnull, "w")
        return EXIT_SUCCESS
    except MemoryError:
        print("uaplan: error: out of memory (the task is larger than this machine allows)", file=sys.stderr)
        return EXIT_FAILURE
    except Exception as e:  # a bug of ours: one line, the traceback on request
        if os.environ.get("UAPLAN_DEBUG"):
            raise
        print(f"uaplan: internal error: {type(e).__name__}: {shorten(str(e))} "
              "(please report it; UAPLAN_DEBUG=1 shows the traceback)", file=sys.stderr)
        return EXIT_FAILURE
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def console() -> NoReturn:
    """The ``uaplan`` program: :func:`main` on ``sys.argv``, then the exit with its code.

    Before the exit, every object still alive is moved out of the garbage collector's reach
    (:func:`gc.freeze`): the interpreter's shutdown would otherwise walk everything numpy,
    Pinocchio and uaplan made, about 45 ms of a 0.5 s ``uaplan solve`` (benchmarks/README.md).
    The shutdown still runs every ``atexit`` handler, flushes the standard streams and joins the
    threads; what it skips is finalizing objects that only a reference cycle keeps, and uaplan
    closes (and syncs) every file it writes before :func:`main` returns.  :func:`main` itself does
    not freeze: a program that calls it, a test suite among them, keeps its collector.
    """
    code = main()
    gc.freeze()
    sys.exit(code)


if __name__ == "__main__":  # pragma: no cover
    console()
