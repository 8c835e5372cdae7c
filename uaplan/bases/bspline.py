"""Cubic B-splines on uniform knots over [0, T]."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .. import limits
from .basis import ControlBasis, check_count


class BSplineBasis(ControlBasis):
    """Cubic B-splines on ``knots`` uniformly spaced knots over [0, T] (``knots + 2`` functions).

    Each function is non-zero on four knot intervals only, so a coefficient changes the control
    locally: useful for long horizons and for controls that must do different things in
    different phases, where global functions (Fourier, Legendre) couple every instant.

    Args:
        knots: Number of knots K >= 2, the end points included (K - 1 intervals).
        horizon: Time horizon T [s].
    """

    name = "bspline"
    size_key = "knots"
    degree = 3

    def __init__(self, knots: int, horizon: float):
        super().__init__(horizon)
        self.knots = check_count("knots", knots, 2, limits.KNOTS)
        inner = np.linspace(0.0, self.horizon, self.knots)
        self._vector = np.concatenate(([0.0] * self.degree, inner, [self.horizon] * self.degree))

    @property
    def n_functions(self) -> int:
        return self.knots + self.degree - 1

    def values(self, t: npt.ArrayLike) -> np.ndarray:
        from scipy.interpolate import BSpline

        t = np.asarray(t, float)
        flat = np.clip(t.ravel(), 0.0, self.horizon)
        out = BSpline.design_matrix(flat, self._vector, self.degree).toarray()
        return out.reshape(t.shape + (self.n_functions,))

    def constant(self) -> np.ndarray:
        return np.ones(self.n_functions)  # B-splines sum to one

    def compiled_spec(self) -> tuple[str, list[float]]:
        return "bspline", list(self._vector)

    def __repr__(self) -> str:
        return f"BSplineBasis(knots={self.knots}, horizon={self.horizon})"
