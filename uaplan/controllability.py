"""Controllability along lambda0: the rank of the Gram matrix (9).

Where the Gram matrix J J^T of the end-point map is singular along lambda0, the inertial
coupling cannot move the end point in every direction from this start, and the iteration (19)
has no direction to offer: such a task is refused, before any iteration, with a
:class:`~uaplan.errors.ControllabilityError` that carries the rank and the goal rows lost.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .errors import ControllabilityError, shown_path

if TYPE_CHECKING:
    from .problem import Problem

#: Along lambda0, a singular value of dx(T)/dlambda below this fraction of the largest means
#: that the Gram matrix (9) is rank-deficient (the task is refused).
RANK_TOLERANCE = 1e-8


def gram_rank(jacobian: np.ndarray) -> tuple[int, np.ndarray]:
    """Rank r of the Gram matrix (9) = J J^T from the singular values of J = dx(T)/dlambda, and
    the unreachable state directions (2n, 2n - r), orthonormal columns."""
    U, singular, _ = np.linalg.svd(jacobian, full_matrices=True)
    rank = int(np.sum(singular > RANK_TOLERANCE * singular[0])) if singular[0] > 0 else 0
    return rank, U[:, rank:]


def check_gram_rank(problem: "Problem", jacobian: np.ndarray, end_point: np.ndarray) -> None:
    """Refuse, naming the joints, a lambda0 along which the Gram matrix (9) is rank-deficient.

    ``jacobian`` is dx(T)/dlambda (with multiple shooting, along lambda0's lifted motion with
    the defects held: :meth:`~uaplan.shooting.ShootingMap.condensed_jacobian`); the rank is that
    of the goal's rows, dk/dx dx(T)/dlambda.
    """
    target = problem.target
    output = target.jacobian(end_point) @ jacobian  # dk/dx is exactly I for a state goal
    n = target.dim
    rank, lost_directions = gram_rank(output)
    if rank < n:
        labels = target.labels
        weight = np.linalg.norm(lost_directions, axis=1)  # how much of each component is lost
        lost = [labels[i] for i in range(n) if weight[i] > 0.3]
        names = sorted({label.split(".")[0] for label in lost})
        steps = problem.settings.steps
        coarse = (f"; the grid of {steps} steps may be too coarse for the basis (raise solver.steps)"
                  if steps < 10 * problem.basis.n_functions else "")
        raise ControllabilityError(
            f"{shown_path(problem.robot.source)}: the Gram matrix (9) along lambda0 has rank {rank} of {n}: "
            "the inertial "
            f"coupling cannot move {', '.join(lost)} ({', '.join(names)}) from this start; "
            f"check the passive joints' axes and masses, or try another control.initial, basis or horizon{coarse}",
            rank, n, lost)
