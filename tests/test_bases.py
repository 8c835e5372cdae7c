"""The paper's truncated Fourier basis and the stacking of lambda."""

import numpy as np
import pytest

from uaplan import FourierBasis


def test_fourier_order_matches_paper():
    basis = FourierBasis(4, 2.0)
    w = 2 * np.pi / 2.0
    t = 0.37
    expected = [1.0]
    for k in range(1, 5):
        expected += [np.sin(k * w * t), np.cos(k * w * t)]
    np.testing.assert_allclose(basis.values(t), expected, rtol=1e-14)
    assert basis.n_functions == 9 and basis.parameter_size(2) == 18


def test_controls_stack_lambda_control_by_control():
    basis = FourierBasis(2, 1.0)
    t = np.array([0.0, 0.1, 0.5])
    lam = np.arange(10.0)
    u = basis.controls(lam, t, 2)
    phi = basis.values(t)
    np.testing.assert_allclose(u[:, 0], phi @ lam[:5])
    np.testing.assert_allclose(u[:, 1], phi @ lam[5:])


def test_fourier_is_orthogonal_on_the_horizon():
    basis = FourierBasis(3, 1.5)
    t = np.linspace(0, 1.5, 20001)
    phi = basis.values(t)
    gram = np.trapezoid(phi[:, :, None] * phi[:, None, :], t, axis=0)
    off = gram - np.diag(np.diag(gram))
    assert np.abs(off).max() < 1e-6


@pytest.mark.parametrize("harmonics", [0, -2, 1.5, True])
def test_invalid_harmonics(harmonics):
    with pytest.raises(ValueError, match="harmonics must be a positive integer"):
        FourierBasis(harmonics, 1.0)


def test_invalid_horizon():
    with pytest.raises(ValueError, match="horizon"):
        FourierBasis(2, 0.0)


# ---- Legendre and cubic B-spline bases ---------------------------------------------------------
from numpy.polynomial import legendre as npleg  # noqa: E402

from uaplan import BSplineBasis, LegendreBasis  # noqa: E402


def test_legendre_matches_numpy_legendre_polynomials():
    basis = LegendreBasis(6, 2.5)
    t = np.linspace(0.0, 2.5, 37)
    s = 2 * t / 2.5 - 1
    expected = np.column_stack([npleg.legval(s, np.eye(7)[k]) for k in range(7)])
    np.testing.assert_allclose(basis.values(t), expected, atol=1e-13)


def test_legendre_gram_is_diagonal_with_the_classical_norms():
    T = 1.5
    basis = LegendreBasis(4, T)
    x, w = npleg.leggauss(10)  # exact for these degrees
    t = (x + 1) * T / 2
    phi = basis.values(t)
    gram = (phi * w[:, None] * T / 2).T @ phi
    np.testing.assert_allclose(gram, np.diag([T / (2 * k + 1) for k in range(5)]), atol=1e-13)


def test_bspline_reproduces_cubic_polynomials_and_sums_to_one():
    T = 2.0
    basis = BSplineBasis(6, T)
    t = np.linspace(0, T, 200)
    phi = basis.values(t)
    np.testing.assert_allclose(phi.sum(axis=1), 1.0, atol=1e-14)
    cubic = 0.3 - 1.2 * t + 0.7 * t**2 - 0.25 * t**3
    c, *_ = np.linalg.lstsq(phi, cubic, rcond=None)
    np.testing.assert_allclose(phi @ c, cubic, atol=1e-12)
    # a smooth non-polynomial function converges at fourth order in the knot spacing
    errors = []
    for knots in (9, 17):
        b = BSplineBasis(knots, T)
        p = b.values(t)
        c, *_ = np.linalg.lstsq(p, np.sin(3 * t), rcond=None)
        errors.append(np.abs(p @ c - np.sin(3 * t)).max())
    assert errors[1] < errors[0] / 10


def test_bspline_functions_are_local():
    basis = BSplineBasis(11, 1.0)  # ten intervals of 0.1
    t = np.linspace(0, 1, 1001)
    phi = basis.values(t)
    support = [(t[phi[:, k] > 1e-12].min(), t[phi[:, k] > 1e-12].max()) for k in range(basis.n_functions)]
    assert all(hi - lo <= 0.4 + 1e-9 for lo, hi in support)
    assert basis.n_functions == 13


@pytest.mark.parametrize("basis", [FourierBasis(3, 1.0), LegendreBasis(3, 1.0), BSplineBasis(5, 1.0)])
def test_constant_coefficients_give_a_unit_control(basis):
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(basis.values(t) @ basis.constant(), 1.0, atol=1e-14)


@pytest.mark.parametrize("cls, value, message", [
    (LegendreBasis, -1, "degree must be an integer >= 0"),
    (BSplineBasis, 1, "knots must be an integer >= 2"),
    (BSplineBasis, 3.0, "knots must be an integer >= 2"),
])
def test_invalid_sizes(cls, value, message):
    with pytest.raises(ValueError, match=message):
        cls(value, 1.0)


@pytest.mark.parametrize("example", ["pr_friction.yaml", "rr_friction.yaml"])
@pytest.mark.parametrize("control", [{"basis": "legendre", "degree": 8}, {"basis": "bspline", "knots": 7}])
def test_other_bases_plan_a_paper_case(example, control):
    import os

    import yaml
    from conftest import EXAMPLES

    from uaplan import plan, task_from_mapping

    with open(os.path.join(EXAMPLES, example)) as f:
        data = yaml.safe_load(f)
    data["control"] = control  # no control.initial: lambda0 is u = 1
    result = plan(task_from_mapping(data, base_dir=EXAMPLES).problem)
    assert result.success, result.message
    assert result.verification.terminal_error < 1e-6 and result.verification.bounds_held
