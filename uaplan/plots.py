"""Figures of a plan, like the paper's figs. 3-10: bounded states, all states, controls and
torques, convergence, and the task-space path with the robot's posture at regular times.

Needs matplotlib; figures are written with the non-interactive Agg backend.
"""

from __future__ import annotations

import os
from typing import Sequence

import numpy as np

from .collision import scene_of
from .constraints import ControlBound, StateBound, TorqueBound
from .errors import ResultFileError
from .outputs import check_output_directory, check_output_file, write_atomically
from .problem import Problem

#: Postures drawn along the path: every T / POSTURES (the paper: PR-bar every 0.2 of T = 1,
#: RR-bar every 0.4 of T = 2).
POSTURES = 5


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - matplotlib is a dependency
        raise ImportError("plots need matplotlib: pip install matplotlib") from e
    return plt


#: The files :func:`plot_result` writes (bounds.png only for a problem with bounds).
FIGURES = ("bounds.png", "states.png", "controls.png", "convergence.png", "path.png")


def _save(fig, out_dir: str, name: str) -> str:
    """Write the figure atomically (:func:`uaplan.outputs.write_atomically`): a PNG is whole or
    the previous one stays."""
    path = os.path.join(out_dir, name)
    try:
        write_atomically(check_output_file("figure", path), lambda f: fig.savefig(f, format="png", dpi=120,
                                                                                  bbox_inches="tight"))
    finally:
        _pyplot().close(fig)
    return path


def plot_bounds(problem: Problem, result, out_dir: str) -> str | None:
    """Each constrained quantity (a state, control or torque, a row of any constraint) against
    time with its limits dotted (figs. 3 and 7); the rows of members that share a ``panel`` (the
    clearances: one line per pair of geometries) in one panel."""
    if not problem.bounds:
        return None
    plt = _pyplot()
    tau = result.tau if any(b.needs_torque for b in problem.bounds) else None
    panels: dict[str, list] = {}  # panel name -> rows (values, label, lower, upper)
    for bound in problem.bounds:
        columns = zip(np.asarray(bound.values(result.x, result.u, tau)).reshape(len(result.t), -1).T,
                      bound.labels, *bound.limits)
        for values, label, lower, upper in columns:
            panels.setdefault(bound.panel or f"row:{len(panels)}", []).append((values, label, lower, upper))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.6 * len(panels)), squeeze=False)
    for ax, (name, rows) in zip(axes[:, 0], panels.items()):
        shared = not name.startswith("row:")
        limits_drawn = set()
        for k, (values, label, lower, upper) in enumerate(rows):
            ax.plot(result.t, values, color=f"C{k % 10}" if shared else "C0", label=label, linewidth=1.2)
            for limit in (lower, upper):
                if np.isfinite(limit) and float(limit) not in limits_drawn:
                    ax.axhline(limit, color="k", linestyle=":", linewidth=1.2)
                    limits_drawn.add(float(limit))
        ax.set_ylabel(name if shared else rows[0][1])
        if shared:  # beside the panel: a dozen pairs would hide their own lines
            ax.legend(fontsize=7, ncol=max(1, len(rows) // 12 + 1), loc="upper left", bbox_to_anchor=(1.01, 1.0))
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    axes[0, 0].set_title("bounded quantities (limits dotted)")
    return _save(fig, out_dir, "bounds.png")


def _hull_2d(points: np.ndarray) -> np.ndarray:
    """The convex hull of 2-D points (Andrew's monotone chain), counter-clockwise."""
    pts = sorted(map(tuple, np.round(points, 12)))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        chain: list = []
        for p in seq:
            while len(chain) >= 2 and ((chain[-1][0] - chain[-2][0]) * (p[1] - chain[-2][1])
                                       - (chain[-1][1] - chain[-2][1]) * (p[0] - chain[-2][0])) <= 0:
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


def draw_obstacles(ax, scene, a: int, b: int) -> None:
    """Each obstacle's outline projected on the world axes (a, b), filled grey and named."""
    if scene is None:
        return
    for obstacle in scene.obstacles:
        hull = _hull_2d(obstacle.outline()[:, [a, b]])
        if len(hull) >= 3:
            ax.fill(hull[:, 0], hull[:, 1], color="0.55", alpha=0.45, zorder=0)
            centre = hull.mean(axis=0)
            ax.annotate(obstacle.name, centre, fontsize=7, ha="center", va="center", color="0.2")
        else:
            ax.plot(hull[:, 0], hull[:, 1], color="0.4", linewidth=3)
    ax.fill([], [], color="0.55", alpha=0.45, label="obstacles")


def _label_state_axes(axes, labels) -> None:
    """A grid of one panel per state: labels and grids, the spare panels hidden, time below."""
    for ax, label in zip(axes.flat, labels):
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(labels):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")


def plot_states(problem: Problem, result, out_dir: str) -> str:
    """Every state component against time, with bounds dotted where there are any."""
    plt = _pyplot()
    labels = problem.robot.state_labels
    n = len(labels)
    goal = problem.target.nominal_state()
    state_goal = goal is not None
    cols = 2
    rows = (n + 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(10, 2.3 * rows), squeeze=False, sharex=True)
    for i, label in enumerate(labels):
        ax = axes.flat[i]
        ax.plot(result.t, result.x[:, i], color="C0")
        ax.plot(result.t[[0]], [np.asarray(problem.start)[i]], "o", color="C3", markersize=4)
        if state_goal:
            ax.plot(result.t[[-1]], [goal[i]], "o", color="C3", markersize=4)
        for bound in problem.bounds:
            if isinstance(bound, StateBound) and bound.index == i:
                for limit in (bound.lower, bound.upper):
                    if np.isfinite(limit):
                        ax.axhline(limit, color="k", linestyle=":", linewidth=1.2)
    _label_state_axes(axes, labels)
    fig.suptitle("states x = (q_a, dq_a, q_b, dq_b); start" + (" and goal" if state_goal else "") + " marked")
    return _save(fig, out_dir, "states.png")


def plot_controls(problem: Problem, result, out_dir: str) -> str:
    """The control u(t) (active accelerations) and the torque tau(t) of the feedback law (3)."""
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for k, joint in enumerate(problem.robot.active_joints):
        top.plot(result.t, result.u[:, k], label=joint.name)
        bottom.plot(result.t, result.tau[:, k], label=joint.name)
    for bound in problem.bounds:
        if not isinstance(bound, (ControlBound, TorqueBound)):
            continue
        ax = top if isinstance(bound, ControlBound) else bottom
        for limit in (bound.lower, bound.upper):
            if np.isfinite(limit):
                ax.axhline(limit, color=f"C{bound.index}", linestyle=":", linewidth=1.2)
    top.set_ylabel("u = active acceleration")
    bottom.set_ylabel("tau (force / torque)")
    bottom.set_xlabel("t [s]")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    top.set_title("control u(t) and actuator torque tau(t)")
    return _save(fig, out_dir, "controls.png")


def plot_convergence(problem: Problem, result, out_dir: str) -> str:
    """||e|| per iteration on a log scale (figs. 6 and 10); with an objective, its value on a
    second axis."""
    plt = _pyplot()
    costs = getattr(result, "costs", None)  # a result file of an older uaplan has none
    costs = np.zeros(0) if costs is None else np.asarray(costs, dtype=float)
    with_cost = bool(costs.size) and bool(np.any(np.isfinite(costs)))
    fig, ax = plt.subplots(figsize=(7, 3.5))
    norms = np.asarray(result.error_norms)
    # obstacle-growth stages before the plan (solver.grow_obstacles), each from where the last ended
    offset = 0
    stages = getattr(result, "stages", ())
    for k, stage in enumerate(stages):
        history = np.asarray(stage.error_norms, dtype=float)
        shade = plt.cm.Greys(0.35 + 0.4 * k / len(stages))
        ax.semilogy(offset + np.arange(history.size), history, marker=".", color=shade,
                    label="obstacles growing, stage by stage" if k == 0 else None)
        ax.axvline(offset, color="0.7", linewidth=0.8, linestyle="--")
        offset += max(history.size - 1, 0)
    if stages:
        ax.axvline(offset, color="0.7", linewidth=0.8, linestyle="--")
    ax.semilogy(offset + np.arange(norms.size), norms, marker=".", color="C0",
                label="the plan (obstacles at full size)" if stages else None)
    ax.axhline(problem.settings.tolerance, color="k", linestyle=":", linewidth=1.2, label="tolerance")
    ax.set_xlabel("iteration")
    ax.set_ylabel("||e||")
    ax.set_title("convergence of the imbalanced Jacobian iteration" + (" and the objective" if with_cost else ""))
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper center")
    if with_cost:
        right = ax.twinx()
        right.plot(np.arange(costs.size), costs, marker=".", color="C1", label="objective")
        right.set_ylabel("objective J", color="C1")
        right.legend(fontsize=8, loc="upper right")
    return _save(fig, out_dir, "convergence.png")


def _plane(points: np.ndarray) -> tuple[int, int]:
    """The two world axes along which the robot moves most."""
    spread = points.reshape(-1, 3).max(axis=0) - points.reshape(-1, 3).min(axis=0)
    first, second = sorted(np.argsort(spread)[-2:])
    return int(first), int(second)


def plot_path(problem: Problem, result, out_dir: str, postures: int = POSTURES, scene=None) -> str:
    """Task-space path of the end of the last link, with the posture drawn every T / postures
    (figs. 4 and 8) and the obstacles projected on the plane of the motion."""
    plt = _pyplot()
    robot = problem.robot
    frames = [robot.link_points(robot.split(x)[0]) for x in result.x]
    points = np.array([p for p, _ in frames])
    segments = frames[0][1]
    a, b = _plane(points)
    axis_names = "xyz"
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot(points[:, -1, a], points[:, -1, b], color="C0", label="end of last link")
    times = np.linspace(0.0, problem.horizon, postures + 1)
    indices = np.unique(np.searchsorted(result.t, times - 1e-12).clip(0, len(result.t) - 1))
    shades = plt.cm.viridis(np.linspace(0.0, 0.9, len(indices)))
    for shade, k in zip(shades, indices):
        p = points[k]
        for parent, child in segments:
            ax.plot(p[[parent, child], a], p[[parent, child], b], color=shade, linewidth=2.5, alpha=0.8)
        ax.plot(p[1:-1, a], p[1:-1, b], "o", color="k", markersize=3)
        ax.annotate(f"{result.t[k]:.1f}", p[-1, [a, b]], fontsize=7, color=shade)
    goal, point = problem.target.nominal_state(), problem.target.target_point()
    if goal is not None:
        goal_points, _ = robot.link_points(robot.split(goal)[0])
        for parent, child in segments:
            ax.plot(goal_points[[parent, child], a], goal_points[[parent, child], b], color="C3", linestyle="--",
                    linewidth=1)
        ax.plot([], [], color="C3", linestyle="--", label="goal posture")
    if point is not None:  # the path of the goal's point and its target
        name, position = point
        path = result.goal_path  # (K, 3) on the grid; empty where the motion is not finite
        ax.plot(path[:, a], path[:, b], color="C1", linewidth=1.5, label=f"{name} (goal point)")
        ax.plot(position[a], position[b], marker="x", color="C3", markersize=12, mew=2.5,
                linestyle="none", label="target")
    scene = scene_of(problem, scene)
    if scene is not None:
        # the robot's motion frames the picture (a half-space is clipped to it)
        plane = points[..., [a, b]].reshape(-1, 2)
        (x0, y0), (x1, y1) = plane.min(axis=0), plane.max(axis=0)
        pad = 0.15 * max(x1 - x0, y1 - y0, 1e-3)
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(y0 - pad, y1 + pad)
        ax.autoscale(False)
        draw_obstacles(ax, scene, a, b)
    ax.set_xlabel(f"{axis_names[a]} [m]")
    ax.set_ylabel(f"{axis_names[b]} [m]")
    ax.set_aspect("equal", adjustable="datalim" if scene is None else "box")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"task-space path, posture every {problem.horizon / postures:g} s")
    return _save(fig, out_dir, "path.png")


def plot_result(problem: Problem, result, out_dir: str, scene=None) -> list[str]:
    """Write every figure of a plan into ``out_dir`` (created if needed); returns their paths.

    ``result`` is a :class:`~uaplan.result.PlanResult` or one read back with
    :func:`~uaplan.result.load_result`; ``scene`` (a :class:`~uaplan.collision.Scene`, a task's
    ``task.scene``) has its obstacles drawn in path.png (by default those of the clearance bounds).
    """
    out_dir = check_output_directory("out_dir", out_dir, FIGURES)
    problem = problem.at_horizon(float(result.t[-1]))  # a free horizon: the one planned
    if not np.all(np.isfinite(result.x)):
        raise ResultFileError(getattr(result, "path", "result"), "holds states that are not finite (the plan "
                                                                  "diverged): there is no motion to draw")
    os.makedirs(out_dir, exist_ok=True)
    paths: Sequence[str | None] = [
        plot_bounds(problem, result, out_dir),
        plot_states(problem, result, out_dir),
        plot_controls(problem, result, out_dir),
        plot_convergence(problem, result, out_dir),
        plot_path(problem, result, out_dir, scene=scene),
    ]
    return [p for p in paths if p is not None]


def plot_trials(problem: Problem, gains, trials, out_dir: str, name: str = "tracking.png") -> str:
    """The Monte-Carlo trials around the plan, a funnel per state: every closed-loop trial (the
    open-loop ones faint, those after identification green) against the reference, from
    :func:`uaplan.closed_loop.simulate_closed_loop`."""
    out_dir = check_output_directory("out_dir", out_dir, (name,))
    os.makedirs(out_dir, exist_ok=True)
    plt = _pyplot()
    labels = problem.robot.state_labels
    n = len(labels)
    rows = (n + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(10, 2.3 * rows), squeeze=False, sharex=True)
    span = np.ptp(gains.x, axis=0) + 1e-9
    for i, label in enumerate(labels):
        ax = axes.flat[i]
        for trial in trials.open_loop:
            ax.plot(trial.t, trial.x[:, i], color="C1", alpha=0.15, linewidth=0.7)
        for trial in trials.closed_loop:
            ax.plot(trial.t, trial.x[:, i], color="C0", alpha=0.35, linewidth=0.7)
        for trial in getattr(trials, "identified", ()):
            ax.plot(trial.t, trial.x[:, i], color="C2", alpha=0.5, linewidth=0.7)
        ax.plot(gains.t, gains.x[:, i], color="k", linewidth=1.2)
        low, high = gains.x[:, i].min() - 0.5 * span[i], gains.x[:, i].max() + 0.5 * span[i]
        ax.set_ylim(low, high)  # an open-loop trial that runs away does not flatten the funnel
    _label_state_axes(axes, labels)
    identified = len(getattr(trials, "identified", ()))
    axes.flat[0].set_title(f"plan (black), closed loop (blue, {len(trials.closed_loop)}), open loop (orange, "
                           f"{len(trials.open_loop)})" + (f", after identification (green, {identified})"
                                                           if identified else ""), fontsize=9)
    fig.tight_layout()
    return _save(fig, out_dir, name)


def _axis(sweep, table, k: int):
    """(positions, tick labels or None, axis label) of the swept key ``k`` for each task: its
    value where it is a number, else the value's number in the key's list."""
    key = sweep.keys[k]
    column = table.column(key)
    if column.dtype.kind == "f":
        return column, None, key
    from .sweep import shown

    texts = [shown(v) for v in sweep.values[k]]
    position = {t: i for i, t in enumerate(texts)}
    return np.array([position.get(t, -1) for t in column], float), texts, key


def plot_sweep(sweep, table, path: str) -> str:
    """A batch over its swept values: with two or more keys on a grid, heat maps of the iterations
    and of the terminal error over the first two (the mean over any others; a cell with a failed
    task is crossed), else both against the first key (failed tasks in red)."""
    plt = _pyplot()
    done = np.array([s != "pending" for s in table.statuses])
    success = table.column("success")
    quantities = [("iterations", table.column("iterations").astype(float), False),
                  ("terminal error", table.column("terminal_error"), True)]
    cost = table.column("cost")
    if np.any(np.isfinite(cost)):
        quantities.append(("cost", cost, False))
    fig, axes = plt.subplots(1, len(quantities), figsize=(4.6 * len(quantities), 3.8), squeeze=False)
    title = f"{table.succeeded} of {len(table)} tasks verified" + (f", {int(np.sum(~done))} pending" if
                                                                    not done.all() else "")
    if len(sweep.keys) >= 2 and sweep.combine == "grid":
        (xs, xticks, xlabel), (ys, yticks, ylabel) = _axis(sweep, table, 1), _axis(sweep, table, 0)
        xu, yu = np.unique(xs), np.unique(ys)
        for ax, (name, values, log) in zip(axes[0], quantities):
            grid = np.full((len(yu), len(xu)), np.nan)
            failed = np.zeros_like(grid, dtype=bool)
            for i, y in enumerate(yu):
                for j, x in enumerate(xu):
                    cell = (xs == x) & (ys == y) & done
                    good = cell & success & np.isfinite(values)
                    if np.any(good):
                        grid[i, j] = np.mean(np.log10(values[good]) if log else values[good])
                    failed[i, j] = bool(np.any(cell & ~success))
            image = ax.pcolormesh(np.arange(len(xu) + 1) - 0.5, np.arange(len(yu) + 1) - 0.5, grid,
                                  cmap="viridis", shading="flat")
            fig.colorbar(image, ax=ax, label=f"log10 {name}" if log else name)
            fi, fj = np.nonzero(failed)
            ax.plot(fj, fi, "x", color="red", markersize=6, label="failed")
            ax.set_xticks(range(len(xu)), [xticks[int(v)] if xticks else f"{v:.3g}" for v in xu], rotation=60,
                          fontsize=7)
            ax.set_yticks(range(len(yu)), [yticks[int(v)] if yticks else f"{v:.3g}" for v in yu], fontsize=7)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.set_title(name)
    else:
        xs, xticks, xlabel = _axis(sweep, table, 0)
        for ax, (name, values, log) in zip(axes[0], quantities):
            ok, bad = done & success, done & ~success
            ax.plot(xs[ok], values[ok], "o", color="C0", markersize=4, label="verified")
            ax.plot(xs[bad], np.where(np.isfinite(values[bad]), values[bad], np.nanmax(values, initial=1.0)), "x",
                    color="red", label="failed")
            if log:
                ax.set_yscale("log")
            if xticks:
                ax.set_xticks(range(len(xticks)), xticks, rotation=60, fontsize=7)
            ax.set_xlabel(xlabel)
            ax.set_title(name)
            ax.grid(True, alpha=0.3)
        axes[0][0].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, os.path.dirname(os.path.abspath(path)), os.path.basename(path))
