"""Explicit Runge-Kutta schemes for the end-point map, as Butcher tableaux.

The end-point map differentiates whichever scheme it integrates with, stage by stage, so its
Jacobian is exact for the discrete map.  A higher order reaches the same accuracy with fewer
steps: the dense re-simulation is within 1e-6 of RK4 at about 1000 steps on the paper's tasks,
and of RK8 at about 100.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class ButcherTableau(NamedTuple):
    """An explicit Runge-Kutta scheme: k_i = f(x + h sum_j a_ij k_j, t + c_i h), x+ = x + h sum b_i k_i.

    Attributes:
        name: Name used in task files (``solver.integrator``).
        order: Order of accuracy.
        a: Strictly lower-triangular stage matrix (s, s).
        b: Weights (s,).
        c: Nodes (s,).
    """

    name: str
    order: int
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray

    @property
    def stages(self) -> int:
        return len(self.b)

    def couplings(self) -> list[list[tuple[int, float]]]:
        """For each stage, the (j, a_ij) with a_ij != 0: the loops skip the zeros."""
        return [[(j, float(self.a[i, j])) for j in range(i) if self.a[i, j] != 0.0] for i in range(self.stages)]


def _tableau(name, order, a, b, c) -> ButcherTableau:
    a, b, c = (np.array(v, dtype=float) for v in (a, b, c))
    for array in (a, b, c):
        array.setflags(write=False)
    return ButcherTableau(name, order, a, b, c)


RK4 = _tableau(
    "rk4", 4,
    [[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0]],
    [1 / 6, 1 / 3, 1 / 3, 1 / 6],
    [0, 0.5, 0.5, 1],
)

# Butcher's sixth-order, seven-stage scheme (Butcher 1964).
RK6 = _tableau(
    "rk6", 6,
    [
        [0, 0, 0, 0, 0, 0, 0],
        [1 / 3, 0, 0, 0, 0, 0, 0],
        [0, 2 / 3, 0, 0, 0, 0, 0],
        [1 / 12, 1 / 3, -1 / 12, 0, 0, 0, 0],
        [-1 / 16, 9 / 8, -3 / 16, -3 / 8, 0, 0, 0],
        [0, 9 / 8, -3 / 8, -3 / 4, 1 / 2, 0, 0],
        [9 / 44, -9 / 11, 63 / 44, 18 / 11, 0, -16 / 11, 0],
    ],
    [11 / 120, 0, 27 / 40, 27 / 40, -4 / 15, -4 / 15, 11 / 120],
    [0, 1 / 3, 2 / 3, 1 / 3, 1 / 2, 1 / 2, 1],
)


def _rk8() -> ButcherTableau:
    # The eighth-order solution of Dormand-Prince 8(5,3), as scipy's DOP853 uses it.
    from . import dop853

    s = dop853.STAGES
    return _tableau("rk8", 8, dop853.A[:s, :s], dop853.B, dop853.C[:s])


RK8 = _rk8()

INTEGRATORS = {tableau.name: tableau for tableau in (RK4, RK6, RK8)}
