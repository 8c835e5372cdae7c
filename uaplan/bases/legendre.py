"""Legendre polynomials on [0, T]."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .. import limits
from .basis import ControlBasis, check_count


class LegendreBasis(ControlBasis):
    """Legendre polynomials on [0, T]: phi_k(t) = P_k(2 t / T - 1), k = 0..degree.

    A polynomial control has no built-in periodicity: where the motion must start and end with
    different accelerations, it needs fewer functions than a Fourier series.

    Args:
        degree: Highest degree d >= 0 (d + 1 functions).
        horizon: Time horizon T [s].
    """

    name = "legendre"
    size_key = "degree"

    def __init__(self, degree: int, horizon: float):
        super().__init__(horizon)
        self.degree = check_count("degree", degree, 0, limits.DEGREE)

    @property
    def n_functions(self) -> int:
        return self.degree + 1

    def values(self, t: npt.ArrayLike) -> np.ndarray:
        s = 2.0 * np.asarray(t, float) / self.horizon - 1.0
        out = np.empty(s.shape + (self.n_functions,))
        out[..., 0] = 1.0
        if self.degree >= 1:
            out[..., 1] = s
        for k in range(1, self.degree):  # Bonnet: (k+1) P_{k+1} = (2k+1) s P_k - k P_{k-1}
            out[..., k + 1] = ((2 * k + 1) * s * out[..., k] - k * out[..., k - 1]) / (k + 1)
        return out

    def compiled_spec(self) -> tuple[str, list[float]]:
        return "legendre", []

    def __repr__(self) -> str:
        return f"LegendreBasis(degree={self.degree}, horizon={self.horizon})"
