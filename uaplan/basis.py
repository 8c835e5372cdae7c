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
    #: Task-file key (under ``control``) of the basis' size argument.
    size_key: str = ""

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

    def constant(self) -> np.ndarray:
        """Coefficients c with phi(t)^T c = 1 for all t: lambda0 defaults to u = 1 on every joint."""
        c = np.zeros(self.n_functions)
        c[0] = 1.0
        return c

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
    size_key = "harmonics"

    def __init__(self, harmonics: int, horizon: float):
        super().__init__(horizon)
        self.harmonics = _count("harmonics", harmonics, 1)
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

    def __repr__(self) -> str:
        return f"FourierBasis(harmonics={self.harmonics}, horizon={self.horizon})"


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
        self.degree = _count("degree", degree, 0)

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

    def __repr__(self) -> str:
        return f"LegendreBasis(degree={self.degree}, horizon={self.horizon})"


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
        self.knots = _count("knots", knots, 2)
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

    def __repr__(self) -> str:
        return f"BSplineBasis(knots={self.knots}, horizon={self.horizon})"


def _count(name: str, value, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        what = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return int(value)


BASES = {cls.name: cls for cls in (FourierBasis, LegendreBasis, BSplineBasis)}
