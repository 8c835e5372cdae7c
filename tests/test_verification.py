"""The dense re-simulation: its DOP853 tableau, and the compiled form against scipy's."""

import numpy as np


def test_the_carried_tableau_is_the_one_scipy_runs():
    """uaplan.dop853 holds the numbers of scipy's DOP853 (read here from scipy's private module,
    which only this test touches), so the compiled re-simulation is scipy's algorithm."""
    import pytest

    coefficients = pytest.importorskip("scipy.integrate._ivp.dop853_coefficients")
    from uaplan import dop853

    for name in ("A", "B", "C", "E3", "E5", "D"):
        assert np.array_equal(getattr(dop853, name), getattr(coefficients, name)), name


# ---- the compiled re-simulation against scipy's ---------------------------------------------------
import os  # noqa: E402

import pytest  # noqa: E402
from conftest import EXAMPLES  # noqa: E402

from uaplan import BSplineBasis, LegendreBasis, Problem, load_task, plan, verify  # noqa: E402
from uaplan import verification  # noqa: E402
from uaplan.kernel import compiled_available  # noqa: E402

needs_kernel = pytest.mark.skipif(not compiled_available() and not os.environ.get("UAPLAN_REQUIRE_KERNEL"),
                                  reason="compiled kernel not built")


def planned(name, basis=None):
    problem = load_task(os.path.join(EXAMPLES, name)).problem
    if basis is not None:
        problem = Problem(problem.robot, problem.start, problem.goal, basis, problem.bounds, None, problem.settings)
    result = plan(problem)
    assert result.success
    return problem, result.lam


@needs_kernel
@pytest.mark.parametrize("name, basis", [
    ("pr_frictionless.yaml", None),
    ("rr_actuator_limits.yaml", None),  # state, control and torque bounds: torques from the kernel
    ("continuous_revolution.yaml", None),
    ("ur5_passive_wrist.yaml", None),
    ("rr_friction.yaml", LegendreBasis(8, 2.0)),
    ("rr_friction.yaml", BSplineBasis(7, 2.0)),
])
def test_compiled_resimulation_equals_scipys(name, basis):
    problem, lam = planned(name, basis)
    a, b = verify(problem, lam, "scipy"), verify(problem, lam, "compiled")
    assert b.message.startswith("compiled") and not a.message.startswith("compiled")
    scale = max(1.0, np.abs(a.x).max())
    np.testing.assert_allclose(b.x, a.x, rtol=0, atol=1e-9 * scale)
    assert b.terminal_error == pytest.approx(a.terminal_error, rel=1e-3, abs=1e-10)
    for x, y in zip(a.bounds, b.bounds):
        assert (x.label, x.held) == (y.label, y.held)
        assert abs(x.minimum - y.minimum) < 1e-8 and abs(x.maximum - y.maximum) < 1e-8


@needs_kernel
def test_a_disagreeing_compiled_model_hands_over_to_scipy(monkeypatch):
    problem, lam = planned("rr_friction.yaml")
    monkeypatch.setattr(verification, "agrees", lambda *args: False)
    assert not verify(problem, lam).message.startswith("compiled")


def test_the_spot_check_catches_wrong_dynamics():
    problem, lam = planned("rr_friction.yaml")
    x = verify(problem, lam, "scipy").x
    u = problem.basis.values(np.zeros(len(verification.SPOT_CHECKS))) @ lam.reshape(1, -1).T

    from uaplan.kernel import agrees, compiled_kernel

    right = compiled_kernel(problem.robot)

    class Wrong:
        articulated_derivative = staticmethod(right.articulated_derivative)

        @staticmethod
        def derivative(state, control):
            return np.asarray(right.derivative(state, control)) * (1 + 1e-6)

    states = x[verification.SPOT_CHECKS]
    assert agrees(right, states, u)
    assert not agrees(Wrong, states, u)


@needs_kernel
def test_compiled_resimulation_reports_a_motion_that_is_not_finite():
    from uaplan import dop853 as c
    from uaplan.kernel import basis_code

    problem, lam = planned("pr_friction.yaml")
    coefficients = lam.copy().reshape(1, -1)
    coefficients[0, 3] = np.inf
    kind, params = basis_code(problem.basis)
    kernel = verification._compiled(problem)
    *_, failure = kernel.resimulate(coefficients, kind, np.asarray(params, float), problem.horizon,
                                    np.asarray(problem.start, float), 1e-11, 1e-12, np.linspace(0, 1, 11),
                                    c.A, c.B, c.C, c.E3, c.E5, c.D, False, 1_000_000, 60.0)
    assert "not finite" in failure


@pytest.mark.parametrize("method", ["scipy", "auto"])
def test_a_lambda_that_is_not_finite_fails_without_integrating(method):
    problem, lam = planned("pr_friction.yaml")
    lam = lam.copy()
    lam[3] = np.nan  # scipy's DOP853 once shrank its step forever on this
    result = verify(problem, lam, method)
    assert not result.success and result.terminal_error == np.inf and "lambda is not finite" in result.message
    assert all(not b.held for b in result.bounds)


def test_scipy_resimulation_stops_where_the_motion_stops_being_finite(monkeypatch):
    problem, lam = planned("pr_friction.yaml")
    dynamics = problem.system.dynamics

    def blows_up(x, u):
        return dynamics(x, u) if abs(x[0]) < 0.1 else np.full_like(x, np.nan)

    monkeypatch.setattr(problem.system, "dynamics", blows_up)
    result = verify(problem, lam, "scipy")
    assert not result.success and "not finite" in result.message and result.terminal_error == np.inf


def test_the_carried_dop853_tableau_satisfies_its_order_conditions():
    """uaplan.dop853 (scipy's numbers, carried so that no private scipy module is imported): the
    quadrature conditions of order 8, consistent rows, error estimators that vanish on the
    constant, and a dense output that ends at the step's solution."""
    from math import factorial

    from uaplan import dop853 as d

    n = d.STAGES
    b, c, A = d.B, d.C[:n], d.A[:n, :n]
    np.testing.assert_allclose(A.sum(axis=1), c, atol=1e-14)  # sum_j a_ij = c_i
    for k in range(1, 9):  # sum_i b_i c_i^(k-1) = 1/k up to order 8
        assert abs(b @ c ** (k - 1) - 1.0 / k) < 1e-13, k
    for k in range(1, 8):  # and the tall-tree conditions b A^(k-1) c^0 ... = 1/k!
        assert abs(b @ np.linalg.matrix_power(A, k - 1) @ np.ones(n) - 1.0 / factorial(k)) < 1e-13, k
    assert abs(d.E5.sum()) < 1e-14 and abs(d.E3.sum()) < 1e-14
    assert np.allclose(d.A[n:, :].sum(axis=1), d.C[n:], atol=1e-14)  # the dense-output stages too
    assert not any(a.flags.writeable for a in (d.A, d.B, d.C, d.D, d.E3, d.E5))
