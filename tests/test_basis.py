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
