"""The URDF's own limits that a plan leaves where the task does not bound them.

A task bounds what its author asked for; the robot's URDF says more: each joint's position
range (``<limit lower upper>``), speed (``velocity``) and actuator effort (``effort``). A plan
that breaks one of them silently is a bug to a user - the motion cannot run on that robot - so
the summary warns about every such limit the dense re-simulation leaves (positions and
velocities at its samples; torques of the active joints on the result's grid), naming the
bound that would hold it. A limit the task bounds (any bound on that joint and quantity) is the
task's to judge and is not repeated here; a continuous joint has no position range, and a
limit of 0 (a passive joint's effort, an unset velocity) is no limit.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np


class LimitExcess(NamedTuple):
    """A URDF limit the plan leaves: the joint, the quantity (``position``, ``velocity`` or
    ``torque``), the limit's interval and the interval the plan reached."""

    joint: str
    quantity: str
    lower: float
    upper: float
    minimum: float
    maximum: float

    def describe(self) -> str:
        return (f"{self.joint}.{self.quantity} reached [{self.minimum:.4g}, {self.maximum:.4g}], outside the URDF's "
                f"limit [{self.lower:g}, {self.upper:g}], which the task does not bound (to hold it: "
                f"{{joint: {self.joint}, quantity: {self.quantity}, urdf_limit: true}})")


def exceeded(problem, x: np.ndarray, tau: np.ndarray | None) -> list[LimitExcess]:
    """Every URDF limit of ``problem``'s robot that the states ``x`` (K, 2n) or the active joints'
    torques ``tau`` (K', m) leave and that no bound of the problem covers."""
    robot, tree = problem.robot, problem.robot.tree
    bounded = {label for b in problem.bounds for label in b.labels}
    out: list[LimitExcess] = []
    if x is None or not np.all(np.isfinite(x)):
        return out
    active = {j.name: k for k, j in enumerate(robot.active_joints)}
    for joint in robot.joints:
        rows = []
        if joint.kind != "continuous":
            rows.append(("position", float(tree.lower[joint.idx_q]), float(tree.upper[joint.idx_q]),
                         x[:, robot.state_index(joint.name, "position")]))
        speed = float(tree.velocity[joint.idx_v])
        rows.append(("velocity", -speed, speed, x[:, robot.state_index(joint.name, "velocity")]))
        if joint.name in active and tau is not None and np.all(np.isfinite(tau)):
            effort = float(tree.effort[joint.idx_v])
            rows.append(("torque", -effort, effort, tau[:, active[joint.name]]))
        for quantity, lower, upper, values in rows:
            if not (math.isfinite(lower) and math.isfinite(upper) and lower < upper):
                continue  # no usable limit in the URDF
            if f"{joint.name}.{quantity}" in bounded:
                continue
            low, high = float(values.min()), float(values.max())
            if low < lower or high > upper:
                out.append(LimitExcess(joint.name, quantity, lower, upper, low, high))
    return out
