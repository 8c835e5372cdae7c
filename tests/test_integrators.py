"""The Butcher tableaux: consistency and their order of accuracy, measured."""

import numpy as np
import pytest

from uaplan.integrators import INTEGRATORS


@pytest.mark.parametrize("name", INTEGRATORS)
def test_tableau_is_consistent_and_explicit(name):
    tableau = INTEGRATORS[name]
    np.testing.assert_allclose(tableau.a.sum(axis=1), tableau.c, atol=1e-14)
    assert tableau.b.sum() == pytest.approx(1.0, abs=1e-14)
    assert np.all(np.triu(tableau.a) == 0)


def _integrate(tableau, f, x0, T, steps):
    h, x = T / steps, np.array(x0, float)
    for k in range(steps):
        t, ks = k * h, []
        for i in range(tableau.stages):
            xs = x + h * sum(tableau.a[i, j] * ks[j] for j in range(i)) if i else x
            ks.append(f(t + tableau.c[i] * h, xs))
        x = x + h * sum(b * ki for b, ki in zip(tableau.b, ks))
    return x


@pytest.mark.parametrize("name", INTEGRATORS)
def test_measured_order_matches_claimed_order(name):
    """A forced pendulum x'' = -sin x + 0.3 cos 2t: halving the step divides the error by 2^order
    (the reference is a much finer RK8 run)."""
    tableau = INTEGRATORS[name]

    def f(t, x):
        return np.array([x[1], -np.sin(x[0]) + 0.3 * np.cos(2 * t)])

    x0, T = [1.0, 0.0], 2.0
    exact = _integrate(INTEGRATORS["rk8"], f, x0, T, 400)
    coarse, fine = 10, 20
    errors = [np.abs(_integrate(tableau, f, x0, T, n) - exact).max() for n in (coarse, fine)]
    measured = np.log2(errors[0] / errors[1])
    assert measured == pytest.approx(tableau.order, abs=0.6), f"measured order {measured:.2f}"
