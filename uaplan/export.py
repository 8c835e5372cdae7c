"""Export a plan for other tools: per sample the time, q, dq, ddq and tau of every joint.

The samples are ``rate`` Hz apart from 0 to the horizon (the last one at T), taken from the dense
re-simulation of the plan (DOP853 at 1e-11), not from the planning grid.  Joints are named by
their URDF names in model order; a passive joint's tau is 0.  Units are SI: s, m or rad (a
continuous joint's unwrapped angle), m/s or rad/s, m/s^2 or rad/s^2, N or N m.

* ``csv``: a header row ``t, <joint>.q, <joint>.dq, <joint>.ddq, <joint>.tau, ...`` (joint by
  joint), then one row per sample; with gains, the columns ``K.<active joint>.<state label>``
  (the gains of :mod:`uaplan.tracking` at the sample, interpolated linearly, in the law
  u = u_ref + K (x - x_ref), the state in the order (q_a, dq_a, q_b, dq_b)).
* ``json``: a ROS ``trajectory_msgs/JointTrajectory``-like record: ``joint_names`` and
  ``points``, each with ``time_from_start`` [s], ``positions``, ``velocities``,
  ``accelerations`` and ``effort`` in ``joint_names`` order; with gains, ``gains`` holds
  ``state_labels``, ``inputs`` and per point ``K`` (m x 2n).

The same CSV columns are the log of a run on the robot that :func:`uaplan.identify` reads
(:func:`read_run`; :func:`write_run` writes a simulated one): ``t`` and every joint's ``.q``,
``.dq`` and ``.tau`` (the torque held from that sample to the next), ``.ddq`` and ``K.`` columns
optional and unused.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from . import limits
from .errors import ProblemError, ResultFileError

FORMATS = ("csv", "json")


def samples(problem, result, rate: float) -> dict[str, Any]:
    """The exported samples: t (K,), q, dq, ddq, tau (K, joints) in model order, and x, u."""
    from .tracking import reference_states, tick_times

    horizon = float(result.t[-1])
    planned = problem.at_horizon(horizon)
    t = tick_times(horizon, rate)
    count = len(t)
    lam = np.asarray(result.lam, float)
    x = reference_states(planned, lam, t)
    robot, system = planned.robot, planned.system
    u = planned.basis.controls(lam, t, robot.m)
    nv = robot.nv
    q, dq, ddq, tau = (np.zeros((count, nv)) for _ in range(4))
    for k in range(count):
        dx, torque = system.dynamics_and_torque(x[k], u[k])
        q[k], dq[k] = x[k][robot.pos_in_x], x[k][robot.vel_in_x]
        ddq[k] = dx[robot.vel_in_x]
        tau[k, robot.idx_a] = torque
    order = np.array([j.idx_v for j in robot.joints])  # model order of the joints
    return {"t": t, "q": q[:, order], "dq": dq[:, order], "ddq": ddq[:, order], "tau": tau[:, order], "x": x,
            "u": u, "names": [j.name for j in robot.joints]}


def _gains_at(gains, t: np.ndarray) -> np.ndarray:
    return np.array([gains.at(time)[0] for time in t])


def _joint_header(names) -> list[str]:
    header = ["t"]
    for name in names:
        header += [f"{name}.q", f"{name}.dq", f"{name}.ddq", f"{name}.tau"]
    return header


def _csv(header: list[str], table: np.ndarray):
    def dump(f):
        f.write((",".join(header) + "\n").encode())
        np.savetxt(f, table, delimiter=",", fmt="%.17g")

    return dump


def write(problem, result, path, fmt: str = "csv", rate: float = 100.0, gains=None) -> str:
    """Write the plan's samples to ``path`` atomically in ``fmt`` (csv or json); returns the path."""
    from .outputs import write_atomically

    if fmt not in FORMATS:
        raise ProblemError.of("format", fmt, f"must be one of {', '.join(FORMATS)}")
    data = samples(problem, result, rate)
    robot = problem.robot
    K = None if gains is None else _gains_at(gains, data["t"])
    if fmt == "csv":
        header = _joint_header(data["names"])
        columns = [data["t"][:, None]]
        per_joint = np.stack([data[key] for key in ("q", "dq", "ddq", "tau")], axis=2)  # (K, joints, 4)
        columns.append(per_joint.reshape(len(data["t"]), -1))
        if K is not None:
            header += [f"K.{a.name}.{label}" for a in robot.active_joints for label in robot.state_labels]
            columns.append(K.reshape(len(data["t"]), -1))
        dump = _csv(header, np.hstack(columns))
    else:
        record: dict[str, Any] = {
            "joint_names": data["names"],
            "units": "SI: s, m or rad, m/s or rad/s, m/s^2 or rad/s^2, N or N m",
            "points": [{"time_from_start": float(data["t"][k]), "positions": data["q"][k].tolist(),
                        "velocities": data["dq"][k].tolist(), "accelerations": data["ddq"][k].tolist(),
                        "effort": data["tau"][k].tolist()} for k in range(len(data["t"]))],
        }
        if K is not None:
            quantity, symbol = ("torque", "tau") if gains.input == "torque" else ("acceleration", "u")
            record["gains"] = {"state_labels": list(robot.state_labels),
                               "inputs": [f"{a.name}.{quantity}" for a in robot.active_joints],
                               "law": f"{symbol} = {symbol}_ref + K (x - x_ref)"}
            for point, gain in zip(record["points"], K):
                point["K"] = gain.tolist()

        def dump(f):
            f.write(json.dumps(record, allow_nan=False).encode())

    return write_atomically(path, dump)


def write_run(path, robot, t: np.ndarray, x: np.ndarray, tau: np.ndarray) -> str:
    """Write a run - sample times (N + 1,), states (N + 1, 2n) in the planning layout and the
    actuator torques (N, m) held from each sample to the next - in the CSV columns above
    (``.ddq`` the velocity change over the sample's tick; the last sample repeats the tick
    before it), atomically; rows up to the first state that is not finite."""
    from .outputs import write_atomically

    t, x, tau = (np.asarray(a, float) for a in (t, x, tau))
    rows = int(np.argmin(np.all(np.isfinite(x), axis=1))) if not np.all(np.isfinite(x)) else len(t)
    if rows < 2:
        raise ProblemError.of("run", "the run", "has fewer than two finite states")
    t, x = t[:rows], x[:rows]
    nv = robot.nv
    q, dq = x[:, robot.pos_in_x], x[:, robot.vel_in_x]
    ddq = np.empty_like(dq)
    ddq[:-1] = np.diff(dq, axis=0) / np.diff(t)[:, None]
    ddq[-1] = ddq[-2]
    torques = np.zeros((rows, nv))
    torques[:-1, robot.idx_a] = tau[: rows - 1]
    torques[-1] = torques[-2]
    order = np.array([j.idx_v for j in robot.joints])
    per_joint = np.stack([a[:, order] for a in (q, dq, ddq, torques)], axis=2).reshape(rows, -1)
    header = _joint_header([j.name for j in robot.joints])
    return write_atomically(path, _csv(header, np.hstack((t[:, None], per_joint))))


def read_run(path, robot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A run's log in the CSV columns above: (t (N + 1,), x (N + 1, 2n) in the planning layout,
    tau (N, m) of the active joints); the file checked (size, header, numbers) before use."""
    from .result import checked_input

    path = checked_input(str(path), limits.LOG_FILE_BYTES)
    try:
        with open(path, "rb") as f:
            text = f.read(limits.LOG_FILE_BYTES + 1).decode("utf-8")
    except UnicodeDecodeError:
        raise ResultFileError(path, "is not UTF-8 text") from None
    lines = text.splitlines()
    if len(lines) < 4:
        raise ResultFileError(path, f"has {len(lines)} lines: a log needs a header and at least three samples")
    if len(lines) > limits.GAIN_SAMPLES + 2:
        raise ResultFileError(path, f"has {len(lines) - 1} samples, more than the limit of {limits.GAIN_SAMPLES + 1}")
    header = [h.strip() for h in lines[0].split(",")]
    names = [j.name for j in robot.joints]
    known = set(_joint_header(names))
    for column in header:
        if column not in known and not column.startswith("K."):
            raise ResultFileError(path, f"has a column {column[:60]!r} that is not t or <joint>.q/.dq/.ddq/.tau of "
                                        f"this robot (joints: {', '.join(names)})")
    if len(set(header)) != len(header):
        raise ResultFileError(path, "names a column twice")
    needed = ["t"] + [f"{n}.{k}" for n in names for k in ("q", "dq", "tau")]
    missing = [c for c in needed if c not in header]
    if missing:
        raise ResultFileError(path, f"has no column {', '.join(missing[:4])}")
    table = np.empty((len(lines) - 1, len(needed)))
    index = [header.index(c) for c in needed]
    for row, line in enumerate(lines[1:], start=2):
        cells = line.split(",")
        if len(cells) != len(header):
            raise ResultFileError(path, f"line {row} has {len(cells)} values, the header {len(header)}")
        try:
            table[row - 2] = [float(cells[i]) for i in index]
        except ValueError:
            raise ResultFileError(path, f"line {row} holds a value that is not a number") from None
    if not np.all(np.isfinite(table)):
        raise ResultFileError(path, "holds values that are not finite")
    t = table[:, 0]
    if not np.all(np.diff(t) > 0):
        raise ResultFileError(path, "t must increase")
    per_joint = table[:, 1:].reshape(len(t), len(names), 3)
    x = np.empty((len(t), robot.state_dim))
    for j, joint in enumerate(robot.joints):
        x[:, robot.pos_in_x[joint.idx_v]] = per_joint[:, j, 0]
        x[:, robot.vel_in_x[joint.idx_v]] = per_joint[:, j, 1]
    tau = np.column_stack([per_joint[:-1, names.index(a.name), 2] for a in robot.active_joints])
    return t, x, tau
