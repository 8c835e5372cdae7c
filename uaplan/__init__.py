"""uaplan: motion planning for underactuated manipulators with friction in a constrained state space.

The method is the imbalanced Jacobian algorithm of the endogenous configuration space approach:
a URDF robot with passive joints (Pinocchio), partial feedback linearization to x' = f(x) + G(x) u,
state bounds as an extra state driven by a smooth plus function, and the iteration (19).

    >>> import uaplan
    >>> task = uaplan.load_task("examples/pr_friction.yaml")
    >>> result = uaplan.plan(task.problem)
    >>> result.success, result.verification.terminal_error
    >>> uaplan.plot_result(task.problem, result, "figures")
    >>> uaplan.export_html(task.problem, result, task.urdf, "motion.html")
"""

__version__ = "0.1.0"

import importlib
import importlib.util
from typing import TYPE_CHECKING

#: Where each public name lives. Importing uaplan imports none of them: each module is imported on
#: first use (PEP 562), so ``uaplan --help`` and ``uaplan check`` do not pay for what they do not
#: use (docs/contributing.md, "Imports").
_HOMES = {
    "BSplineBasis": "bases",
    "ControlBasis": "bases",
    "FourierBasis": "bases",
    "LegendreBasis": "bases",
    "Bound": "constraints",
    "Constraint": "constraints",
    "ControlBound": "constraints",
    "StateBound": "constraints",
    "TorqueBound": "constraints",
    "ControlSystem": "control_system",
    "ControlEffort": "costs",
    "Duration": "costs",
    "RunningCost": "costs",
    "StateSquared": "costs",
    "TorqueEffort": "costs",
    "EndPointMap": "end_point_map",
    "Trajectory": "end_point_map",
    "BatchError": "errors",
    "ControllabilityError": "errors",
    "ModelError": "errors",
    "OutputError": "errors",
    "ProblemError": "errors",
    "ResultFileError": "errors",
    "TaskError": "errors",
    "UaplanError": "errors",
    "ImbalancedJacobianPlanner": "planner",
    "Iteration": "planner",
    "plan": "restarts",
    "batch": "batches",
    "Sweep": "sweep",
    "load_sweep": "sweep",
    "Table": "manifest",
    "Problem": "problem",
    "SolverSettings": "problem",
    "Clearance": "constraints",
    "Scene": "collision",
    "Obstacle": "obstacles",
    "Sphere": "obstacles",
    "Box": "obstacles",
    "Capsule": "obstacles",
    "Cylinder": "obstacles",
    "Halfspace": "obstacles",
    "Mesh": "obstacles",
    "export_html": "playback",
    "play": "playback",
    "FrameGoal": "goals",
    "Goal": "goals",
    "StateGoal": "goals",
    "FreeHorizon": "horizon",
    "Objective": "objective",
    "Penalty": "penalty",
    "smooth_plus": "penalty",
    "plot_result": "plots",
    "PlanResult": "result",
    "SavedResult": "result",
    "StageReport": "result",
    "Status": "result",
    "load_result": "result",
    "Joint": "robot",
    "Robot": "robot",
    "Task": "task",
    "load_task": "task",
    "task_from_mapping": "task",
    "BoundReport": "verification",
    "Verification": "verification",
    "verify": "verification",
    "Gains": "tracking",
    "TrackingWeights": "tracking",
    "load_gains": "tracking",
    "tracking_gains": "tracking",
    "ModelUncertainty": "closed_loop",
    "simulate_closed_loop": "closed_loop",
    "Identification": "identification",
    "identify": "identification",
    "read_run": "export",
    "write_run": "export",
}


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        if not name.startswith("_") and importlib.util.find_spec(f"{__name__}.{name}") is not None:
            return importlib.import_module(f".{name}", __name__)  # a submodule: uaplan.robot
        raise AttributeError(f"module 'uaplan' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{home}", __name__), name)
    globals()[name] = value  # the next access is a plain lookup
    return value


def __dir__():
    return sorted(set(globals()) | set(_HOMES))


if TYPE_CHECKING:  # what a type checker and an editor see
    from .bases import BSplineBasis, ControlBasis, FourierBasis, LegendreBasis  # noqa: F401
    from .constraints import Bound, Constraint, ControlBound, StateBound, TorqueBound  # noqa: F401
    from .control_system import ControlSystem  # noqa: F401
    from .costs import ControlEffort, Duration, RunningCost, StateSquared, TorqueEffort  # noqa: F401
    from .end_point_map import EndPointMap, Trajectory  # noqa: F401
    from .errors import (BatchError, ControllabilityError, ModelError, OutputError, ProblemError,  # noqa: F401
                         ResultFileError, TaskError, UaplanError)
    from .planner import ImbalancedJacobianPlanner, Iteration  # noqa: F401
    from .restarts import plan  # noqa: F401
    from .batches import batch  # noqa: F401
    from .sweep import Sweep, load_sweep  # noqa: F401
    from .manifest import Table  # noqa: F401
    from .problem import Problem, SolverSettings  # noqa: F401
    from .constraints import Clearance  # noqa: F401
    from .collision import Scene  # noqa: F401
    from .obstacles import Box, Capsule, Cylinder, Halfspace, Mesh, Obstacle, Sphere  # noqa: F401
    from .playback import export_html, play  # noqa: F401
    from .goals import FrameGoal, Goal, StateGoal  # noqa: F401
    from .horizon import FreeHorizon  # noqa: F401
    from .objective import Objective  # noqa: F401
    from .penalty import Penalty, smooth_plus  # noqa: F401
    from .plots import plot_result  # noqa: F401
    from .result import PlanResult, SavedResult, StageReport, Status, load_result  # noqa: F401
    from .robot import Joint, Robot  # noqa: F401
    from .task import Task, load_task, task_from_mapping  # noqa: F401
    from .verification import BoundReport, Verification, verify  # noqa: F401
    from .tracking import Gains, TrackingWeights, load_gains, tracking_gains  # noqa: F401
    from .closed_loop import ModelUncertainty, simulate_closed_loop  # noqa: F401
    from .identification import Identification, identify  # noqa: F401
    from .export import read_run, write_run  # noqa: F401

__all__ = [
    "BSplineBasis",
    "BatchError",
    "Bound",
    "Box",
    "Capsule",
    "Clearance",
    "Cylinder",
    "Halfspace",
    "Mesh",
    "Obstacle",
    "Scene",
    "Sphere",
    "BoundReport",
    "Constraint",
    "ControlBasis",
    "ControlBound",
    "ControlEffort",
    "ControlSystem",
    "ControllabilityError",
    "Duration",
    "EndPointMap",
    "FourierBasis",
    "FrameGoal",
    "Identification",
    "FreeHorizon",
    "Gains",
    "Goal",
    "ImbalancedJacobianPlanner",
    "Iteration",
    "Joint",
    "LegendreBasis",
    "ModelError",
    "ModelUncertainty",
    "Objective",
    "OutputError",
    "Penalty",
    "PlanResult",
    "Problem",
    "ProblemError",
    "ResultFileError",
    "Robot",
    "RunningCost",
    "SavedResult",
    "StageReport",
    "SolverSettings",
    "StateBound",
    "StateGoal",
    "StateSquared",
    "Status",
    "Sweep",
    "Table",
    "Task",
    "TaskError",
    "TorqueBound",
    "TorqueEffort",
    "TrackingWeights",
    "Trajectory",
    "UaplanError",
    "Verification",
    "__version__",
    "batch",
    "export_html",
    "identify",
    "load_gains",
    "load_result",
    "load_sweep",
    "load_task",
    "plan",
    "simulate_closed_loop",
    "play",
    "plot_result",
    "read_run",
    "smooth_plus",
    "task_from_mapping",
    "tracking_gains",
    "verify",
    "write_run",
]
