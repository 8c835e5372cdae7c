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

from .bases import BSplineBasis, ControlBasis, FourierBasis, LegendreBasis
from .constraints import Bound, Constraint, ControlBound, StateBound, TorqueBound
from .control_system import ControlSystem
from .costs import ControlEffort, Duration, RunningCost, StateSquared, TorqueEffort
from .end_point_map import EndPointMap, Trajectory
from .errors import (ControllabilityError, ModelError, OutputError, ProblemError, ResultFileError, TaskError,
                     UaplanError)
from .planner import ImbalancedJacobianPlanner, Iteration
from .restarts import plan
from .problem import Problem, SolverSettings
from .playback import export_html, play
from .goals import FrameGoal, Goal, StateGoal
from .horizon import FreeHorizon
from .objective import Objective
from .penalty import Penalty, smooth_plus
from .plots import plot_result
from .result import PlanResult, SavedResult, Status, load_result
from .robot import Joint, Robot
from .task import Task, load_task, task_from_mapping
from .verification import BoundReport, Verification, verify
from .tracking import Gains, TrackingWeights, load_gains, tracking_gains
from .closed_loop import ModelUncertainty, simulate_closed_loop
from .identification import Identification, identify
from .export import read_run, write_run

__all__ = [
    "BSplineBasis",
    "Bound",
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
    "SolverSettings",
    "StateBound",
    "StateGoal",
    "StateSquared",
    "Status",
    "Task",
    "TaskError",
    "TorqueBound",
    "TorqueEffort",
    "TrackingWeights",
    "Trajectory",
    "UaplanError",
    "Verification",
    "__version__",
    "export_html",
    "identify",
    "load_gains",
    "load_result",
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
