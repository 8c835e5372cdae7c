"""uaplan: motion planning for underactuated manipulators with friction in a constrained state space.

The method is the imbalanced Jacobian algorithm of the endogenous configuration space approach:
a URDF robot with passive joints (Pinocchio), partial feedback linearization to x' = f(x) + G(x) u,
state bounds as an extra state driven by a smooth plus function, and the iteration (19).

    >>> import uaplan
    >>> task = uaplan.load_task("examples/pr_friction.yaml")
    >>> result = uaplan.plan(task.problem)
    >>> result.success, result.verification.terminal_error
"""

__version__ = "0.1.0"

from .basis import ControlBasis, FourierBasis
from .constraints import Bound, Penalty, smooth_plus
from .control_system import ControlSystem
from .end_point_map import EndPointMap, Trajectory
from .errors import ModelError, TaskError, UaplanError
from .planner import ImbalancedJacobianPlanner, Iteration, plan
from .problem import Problem, SolverSettings
from .result import PlanResult, Status
from .robot import Joint, Robot
from .task import Task, load_task, task_from_mapping
from .verification import BoundReport, Verification, verify

__all__ = [
    "Bound",
    "BoundReport",
    "ControlBasis",
    "ControlSystem",
    "EndPointMap",
    "FourierBasis",
    "ImbalancedJacobianPlanner",
    "Iteration",
    "Joint",
    "ModelError",
    "Penalty",
    "PlanResult",
    "Problem",
    "Robot",
    "SolverSettings",
    "Status",
    "Task",
    "TaskError",
    "Trajectory",
    "UaplanError",
    "Verification",
    "__version__",
    "load_task",
    "plan",
    "smooth_plus",
    "task_from_mapping",
    "verify",
]
