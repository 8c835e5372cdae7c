"""Control bases: the finite representation u(t) = P(t) lambda of the endogenous configuration.

P(t) = blockdiag(phi(t)^T, ..., phi(t)^T) (one block per active joint), so lambda stacks the
coefficients control by control: lambda = (lambda_1, ..., lambda_m), each of length
``n_functions``.
"""

from __future__ import annotations

import abc
import math

import numpy as np
import numpy.typing as npt


class ControlBasis(abc.ABC):
    """Scalar basis functions phi_1..phi_k on [0, T], shared by every control channel."""

    #: Name used in task files (``control.basis``).
    name: str = ""

    def __init__(self, horizon: float):
        if not (isinstance(horizon, (int, float)) and math.isfinite(horizon) and horizon > 0):
            raise ValueError(f"horizon must be a positive number, got {horizon!r}")
        self.horizon = float(horizon)

    @property
    @abc.abstractmethod
    def n_functions(self) -> int:
        """Number k of scalar functions."""

    @abc.abstractmethod
    def values(self, t: npt.ArrayLike) -> np.ndarray:
        """phi(t): shape (k,) for a scalar t, (len(t), k) for an array."""

    def parameter_size(self, controls: int) -> int:
        """Length s of lambda for ``controls`` control channels."""
        return controls * self.n_functions

    def controls(self, lam: npt.ArrayLike, t: npt.ArrayLike, controls: int) -> np.ndarray:
        """u(t) = P(t) lambda: shape (len(t), controls) for an array t."""
        coefficients = np.asarray(lam, float).reshape(controls, self.n_functions)
        return np.atleast_2d(self.values(t)) @ coefficients.T


class FourierBasis(ControlBasis):
    """The truncated Fourier series of the paper (Sec. 4):

    phi(t) = (1, sin wt, cos wt, sin 2wt, cos 2wt, ..., sin hwt, cos hwt),  w = 2 pi / T.

    Args:
        harmonics: Number h >= 1 of harmonics.
        horizon: Time horizon T [s].
    """

    name = "fourier"

    def __init__(self, harmonics: int, horizon: float):
        super().__init__(horizon)
        if isinstance(harmonics, bool) or not isinstance(harmonics, (int, np.integer)) or harmonics < 1:
            raise ValueError(f"harmonics must be a positive integer, got {harmonics!r}")
        self.harmonics = int(harmonics)
        self.omega = 2.0 * math.pi / self.horizon
        self._k = np.arange(1, self.harmonics + 1)

    @property
    def n_functions(self) -> int:
        return 2 * self.harmonics + 1

    def values(self, t: npt.ArrayLike) -> np.ndarray:
        t = np.asarray(t, float)
        angle = np.multiply.outer(t, self._k) * self.omega
        out = np.empty(t.shape + (self.n_functions,))
        out[..., 0] = 1.0
        out[..., 1::2] = np.sin(angle)
        out[..., 2::2] = np.cos(angle)
        return out

    def __repr__(self) -> str:
        return f"FourierBasis(harmonics={self.harmonics}, horizon={self.horizon})"


BASES = {FourierBasis.name: FourierBasis}
