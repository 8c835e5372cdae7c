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
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from .errors import ProblemError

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


def write(problem, result, path, fmt: str = "csv", rate: float = 100.0, gains=None) -> str:
    """Write the plan's samples to ``path`` atomically in ``fmt`` (csv or json); returns the path."""
    from .outputs import write_atomically

    if fmt not in FORMATS:
        raise ProblemError.of("format", fmt, f"must be one of {', '.join(FORMATS)}")
    data = samples(problem, result, rate)
    robot = problem.robot
    K = None if gains is None else _gains_at(gains, data["t"])
    if fmt == "csv":
        header = ["t"]
        for name in data["names"]:
            header += [f"{name}.q", f"{name}.dq", f"{name}.ddq", f"{name}.tau"]
        columns = [data["t"][:, None]]
        per_joint = np.stack([data[key] for key in ("q", "dq", "ddq", "tau")], axis=2)  # (K, joints, 4)
        columns.append(per_joint.reshape(len(data["t"]), -1))
        if K is not None:
            header += [f"K.{a.name}.{label}" for a in robot.active_joints for label in robot.state_labels]
            columns.append(K.reshape(len(data["t"]), -1))
        table = np.hstack(columns)

        def dump(f):
            f.write((",".join(header) + "\n").encode())
            np.savetxt(f, table, delimiter=",", fmt="%.17g")
    else:
        record: dict[str, Any] = {
            "joint_names": data["names"],
            "units": "SI: s, m or rad, m/s or rad/s, m/s^2 or rad/s^2, N or N m",
            "points": [{"time_from_start": float(data["t"][k]), "positions": data["q"][k].tolist(),
                        "velocities": data["dq"][k].tolist(), "accelerations": data["ddq"][k].tolist(),
                        "effort": data["tau"][k].tolist()} for k in range(len(data["t"]))],
        }
        if K is not None:
            record["gains"] = {"state_labels": list(robot.state_labels),
                               "inputs": [f"{a.name}.acceleration" for a in robot.active_joints],
                               "law": "u = u_ref + K (x - x_ref)"}
            for point, gain in zip(record["points"], K):
                point["K"] = gain.tolist()

        def dump(f):
            f.write(json.dumps(record, allow_nan=False).encode())

    return write_atomically(path, dump)
