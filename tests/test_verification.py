"""The dense re-simulation's sampling."""

import numpy as np
from scipy.integrate import solve_ivp

from uaplan.verification import _sample


def test_sampling_step_by_step_equals_scipys_dense_output():
    sol = solve_ivp(lambda t, y: np.array([y[1], -np.sin(y[0]) - 0.1 * y[1]]), (0.0, 3.0), [1.0, 0.0],
                    method="DOP853", rtol=1e-10, dense_output=True)
    t = np.concatenate((np.linspace(0.0, 3.0, 5001), sol.t))  # include the step times themselves
    t.sort()
    np.testing.assert_allclose(_sample(sol, t), sol.sol(t).T, rtol=0, atol=1e-13)
