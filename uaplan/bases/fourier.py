"""The paper's truncated Fourier series (Sec. 4)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .. import limits
from .basis import ControlBasis, check_count


class FourierBasis(ControlBasis):
    """The truncated Fourier series of the paper (Sec. 4):

    phi(t) = (1, sin wt, cos wt, sin 2wt, cos 2wt, ..., sin hwt, cos hwt),  w = 2 pi / T.

    Args:
        harmonics: Number h >= 1 of harmonics.
        horizon: Time horizon T [s].
    """

    name = "fourier"
    size_key = "harmonics"

    def __init__(self, harmonics: int, horizon: float):
        super().__init__(horizon)
        self.harmonics = check_count("harmonics", harmonics, 1, limits.HARMONICS)
        self.omega = 2.0 * math.pi / self.horizon
        self._k = np.arange(1, self.harmonics + 1)
        self._k_omega = self._k * self.omega

    @property
    def n_functions(self) -> int:
        return 2 * self.harmonics + 1

    def values(self, t: npt.ArrayLike) -> np.ndarray:
        if isinstance(t, float):  # the re-simulation's per-step call: the short way
            angle = self._k_omega * t
            out = np.empty(self.n_functions)
            out[0] = 1.0
            out[1::2] = np.sin(angle)
            out[2::2] = np.cos(angle)
            return out
        t = np.asarray(t, float)
        angle = np.multiply.outer(t, self._k) * self.omega
        out = np.empty(t.shape + (self.n_functions,))
        out[..., 0] = 1.0
        out[..., 1::2] = np.sin(angle)
        out[..., 2::2] = np.cos(angle)
        return out

    def compiled_spec(self) -> tuple[str, list[float]]:
        return "fourier", [self.omega]

    def __repr__(self) -> str:
        return f"FourierBasis(harmonics={self.harmonics}, horizon={self.horizon})"
