"""The bounds' penalty: the rate of the extra state x_pen of (10), built from any constraints.

A constraint ``lower <= z <= upper`` (:mod:`uaplan.constraints`) contributes
``p(z - upper, beta) + p(lower - z, beta)`` per row to the rate, with the smooth plus function

    p(y, beta) = y + log(1 + exp(-beta y)) / beta = log(1 + exp(beta y)) / beta,   (10)

whose derivative is the logistic function sigmoid(beta y).  The gradient goes through x and u
(and through tau(x, u) for rows that use the torques), so the sensitivity of x_pen(T) collects
both dx/dlambda and du/dlambda = P(t).  p never vanishes: inside a bound at distance d it is
about exp(-beta d) / beta, so a motion that keeps the penalty integral below the tolerance stays
some margin inside its bounds (about 0.05-0.1 for beta = 100).

**Sharpness from the bounds.**  That margin, about ``ln(1 / (beta P*)) / beta`` for a second near
a bound (P* the penalty target, docs/task_file.md "Margins"), is in the bound's own units: 0.1 at
beta = 100 is nothing to a torque bound of 50 N m and more than the whole range of a finger's
0.04 m.  Where the task gives no ``beta``, :func:`fitting_beta` takes the least beta >= 100 whose
margin fits in :data:`MARGIN_SHARE` of the narrowest two-sided bound's width, so that a plan
can run inside a narrow bound at all; a given beta whose margin does not fit is said in the
summary (:func:`beta_note`).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from . import limits
from .constraints import SOURCES, Bound, Constraint
from .errors import ProblemError


#: The sharpness beta of p(x, beta) where the bounds ask for no more: the paper's.
DEFAULT_BETA = 100.0
#: An automatic beta keeps the penalty's margin within this share of the narrowest bound's width.
MARGIN_SHARE = 0.25


def margin(beta: float, target: float) -> float:
    """The distance d from a bound at which a second spent there costs the penalty target:
    exp(-beta d) / beta = target, so d = ln(1 / (beta target)) / beta (0 when beta target >= 1)."""
    return max(0.0, math.log(1.0 / (beta * target))) / beta


def narrowest(constraints: Sequence[Constraint]) -> tuple[str, float] | None:
    """The label and width of the narrowest row with a lower and an upper limit, or None."""
    best = None
    for c in constraints:
        lower, upper = c.limits
        for label, lo, hi in zip(c.labels, lower, upper):
            if np.isfinite(lo) and np.isfinite(hi) and (best is None or hi - lo < best[1]):
                best = (label, float(hi - lo))
    return best


def fitting_beta(constraints: Sequence[Constraint], target: float) -> float:
    """The least beta >= :data:`DEFAULT_BETA` (at most ``limits.BETA``) whose :func:`margin` fits in
    :data:`MARGIN_SHARE` of the narrowest two-sided bound's width (the margin falls as beta grows)."""
    row = narrowest(constraints)
    if row is None or margin(DEFAULT_BETA, target) <= MARGIN_SHARE * row[1]:
        return DEFAULT_BETA
    room = MARGIN_SHARE * row[1]
    low, high = DEFAULT_BETA, limits.BETA
    if margin(high, target) > room:
        return high
    for _ in range(60):  # bisection on log(beta): the margin is monotone there
        middle = math.sqrt(low * high)
        low, high = (middle, high) if margin(middle, target) > room else (low, middle)
    unit = 10.0 ** (math.floor(math.log10(high)) - 2)  # up to three digits, to read in the summary
    return min(float(limits.BETA), math.ceil(high / unit) * unit)  # (rounded up: it still fits)


def beta_note(constraints: Sequence[Constraint], beta: float, target: float, given: bool) -> str | None:
    """A line for the summary: the beta chosen from a narrow bound, or a given beta whose margin
    does not fit in the narrowest bound; None where there is nothing to say."""
    row = narrowest(constraints)
    if row is None:
        return None
    label, width = row
    if not given:
        if beta <= DEFAULT_BETA:
            return None
        return (f"beta {beta:g}, chosen from the narrowest bound ({label}, width {width:.4g}): the penalty keeps "
                f"about {margin(beta, target):.3g} from a bound, within {MARGIN_SHARE:g} of that width")
    if margin(beta, target) <= MARGIN_SHARE * width:
        return None
    return (f"beta {beta:g} keeps about {margin(beta, target):.3g} from a bound, more than {MARGIN_SHARE:g} of the "
            f"narrowest bound's width ({label}, {width:.4g}): a plan may not fit inside it; beta "
            f"{fitting_beta(constraints, target):g} would (or leave beta out)")


def smooth_plus(y: np.ndarray, beta: float) -> tuple[np.ndarray, np.ndarray]:
    """p(y, beta) of Eq. (10) and its derivative dp/dy, overflow-free."""
    by = beta * np.asarray(y, float)
    e = np.exp(-np.abs(by))  # the logistic function from the side where exp cannot overflow
    return np.logaddexp(0.0, by) / beta, np.where(by >= 0.0, 1.0 / (1.0 + e), e / (1.0 + e))


class Penalty:
    """The rate sum_rows p(z - upper) + p(lower - z) of the extra state (10), with its gradient.

    Box bounds (a component of x, u or tau) are gathered into selection matrices once; any other
    constraint is asked for its values and Jacobians at each stage.

    Args:
        constraints: The constraints (:class:`~uaplan.constraints.Constraint`), e.g. bounds on
            states, controls and torques.
        beta: Sharpness beta > 0 of the smooth plus function.
        state_dim: Dimension 2n of x.
        control_dim: Number m of controls.
    """

    def __init__(self, constraints: Sequence[Constraint], beta: float, state_dim: int, control_dim: int = 0):
        if not beta > 0:
            raise ProblemError.of("beta", beta, "must be > 0")
        self.constraints = tuple(constraints)
        for i, c in enumerate(self.constraints):
            if not isinstance(c, Constraint):
                raise ProblemError.of(f"constraints[{i}]", c, "must be a uaplan Constraint (such as a Bound)")
        self.beta = float(beta)
        self.state_dim = state_dim
        self.control_dim = control_dim
        lower, upper = zip(*(c.limits for c in self.constraints)) if self.constraints else ((), ())
        self.lower = np.concatenate(lower) if lower else np.zeros(0)
        self.upper = np.concatenate(upper) if upper else np.zeros(0)
        self.rows = int(self.lower.size)
        #: Whether the torques tau(x, u) of (3) are needed.
        self.needs_torque = any(c.needs_torque for c in self.constraints)
        # the rows of each constraint; box bounds as (source, rows, components) groups, found once
        starts = np.cumsum([0] + [c.size for c in self.constraints])
        self._general = [(slice(a, b), c) for a, b, c in zip(starts[:-1], starts[1:], self.constraints)
                         if not isinstance(c, Bound)]
        boxes = [(row, SOURCES[c.kind], c.index) for row, c in zip(starts[:-1], self.constraints)
                 if isinstance(c, Bound)]
        self._groups = []
        for source in range(len(SOURCES)):
            group = np.array([r for r, s, _ in boxes if s == source], dtype=int)
            if group.size:
                self._groups.append((source, group, np.array([i for _, s, i in boxes if s == source], dtype=int)))
        # maps the box rows' derivatives to gradients over x, u and tau (two bounds may share a component)
        self._to_x = np.zeros((self.rows, state_dim))
        self._to_u = np.zeros((self.rows, control_dim))
        self._to_tau = np.zeros((self.rows, control_dim))
        for row, source, index in boxes:
            (self._to_x, self._to_u, self._to_tau)[source][row, index] = 1.0

    def __bool__(self) -> bool:
        return bool(self.constraints)

    def quantities(self, x: np.ndarray, u: np.ndarray | None = None, tau: np.ndarray | None = None,
                   general: bool = True) -> np.ndarray:
        """z of every row at one state x, control u and torque tau (rows,); with ``general``
        False only the box bounds' rows are filled."""
        z = np.empty(self.rows)
        for source, rows, index in self._groups:
            z[rows] = np.asarray((x, u, tau)[source])[index]
        if general:
            for part, c in self._general:
                z[part] = c.values(x, u, tau)
        return z

    def value(self, x: np.ndarray, u: np.ndarray | None = None, tau: np.ndarray | None = None) -> float:
        """The penalty rate at state x, control u and torque tau (the latter two where used)."""
        z = self.quantities(x, u, tau)
        beta = self.beta
        return float(np.logaddexp(0.0, beta * (z - self.upper)).sum()
                     + np.logaddexp(0.0, beta * (self.lower - z)).sum()) / beta

    def value_and_gradient(self, x, u=None, tau=None, dtau_dx=None, dtau_du=None):
        """The penalty rate and its gradients with respect to x and u.

        Returns:
            ``(value, d/dx (2n,), d/du (m,))``; tau's Jacobians are needed only where a
            constraint uses the torques.
        """
        z = self.quantities(x, u, tau, general=False)
        jacobians = []
        for rows, c in self._general:  # values and Jacobians in one call: a distance's share their work
            z[rows], jacobian = c.values_and_jacobians(x, u, tau)
            jacobians.append(jacobian)
        up, dup = smooth_plus(z - self.upper, self.beta)
        lo, dlo = smooth_plus(self.lower - z, self.beta)
        dz = dup - dlo
        gx = dz @ self._to_x
        gu = dz @ self._to_u
        dtau = dz @ self._to_tau if self.needs_torque else None
        for (rows, c), (jx, ju, jtau) in zip(self._general, jacobians):
            gx = gx + dz[rows] @ jx
            gu = gu + dz[rows] @ ju
            if jtau is not None:
                dtau = dtau + dz[rows] @ jtau
        if self.needs_torque:
            gx = gx + dtau @ dtau_dx
            gu = gu + dtau @ dtau_du
        return float(up.sum() + lo.sum()), gx, gu

    def compiled_spec(self) -> list[tuple[str, int]] | None:
        """Each constraint's (kind name, index) for the compiled kernel, or None where one has no
        compiled form (:meth:`python_only` names them; the problem then runs in Python)."""
        specs = [c.compiled_spec() for c in self.constraints]
        return None if any(spec is None for spec in specs) else specs  # type: ignore[return-value]

    def python_only(self) -> list[Constraint]:
        """The constraints that have no compiled form."""
        return [c for c in self.constraints if c.compiled_spec() is None]
