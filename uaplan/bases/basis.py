"""The control basis: the finite representation u(t) = P(t) lambda of the endogenous configuration.

P(t) = blockdiag(phi(t)^T, ..., phi(t)^T) (one block per active joint), so lambda stacks the
coefficients control by control: lambda = (lambda_1, ..., lambda_m), each of length
``n_functions``.
"""

from __future__ import annotations

import abc
import math

import numpy as np
import numpy.typing as npt

from .. import limits, validation
from ..errors import ProblemError


class ControlBasis(abc.ABC):
    """Scalar basis functions phi_1..phi_k on [0, T], shared by every control channel."""

    #: Name used in task files (``control.basis``).
    name: str = ""
    #: Task-file key (under ``control``) of the basis' size argument.
    size_key: str = ""

    def __init__(self, horizon: float):
        low, high = limits.HORIZON
        if isinstance(horizon, bool) or not (isinstance(horizon, (int, float, np.integer, np.floating))
                                             and math.isfinite(horizon) and low <= horizon <= high):
            raise ProblemError.of("horizon", horizon, f"must be a number in [{low:g}, {high:g}] [s]")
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

    def compiled_spec(self) -> tuple[str, list[float]] | None:
        """How the compiled kernel evaluates phi(t): (its kind's name in the kernel's
        ``BASIS_KINDS``, parameters), or None where it cannot (the re-simulation then runs on
        scipy)."""
        return None

    def with_horizon(self, horizon: float) -> "ControlBasis":
        """The same basis on [0, horizon]: phi_new(t) = phi(t T / horizon) (every member is
        defined through t / T, so this is the time scaling of a free horizon)."""
        return type(self)(getattr(self, self.size_key), horizon)  # type: ignore[call-arg]

    def parameter_size(self, controls: int) -> int:
        """Length s of lambda for ``controls`` control channels."""
        return controls * self.n_functions

    def controls(self, lam: npt.ArrayLike, t: npt.ArrayLike, controls: int) -> np.ndarray:
        """u(t) = P(t) lambda: shape (len(t), controls) for an array t."""
        coefficients = np.asarray(lam, float).reshape(controls, self.n_functions)
        return np.atleast_2d(self.values(t)) @ coefficients.T



def check_count(name: str, value, minimum: int, maximum: int) -> int:
    """``value`` as an int in [minimum, maximum], or ProblemError naming ``name``."""
    return validation.integer(name, value, minimum, maximum)
