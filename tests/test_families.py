"""The constraint and cost families: a member defined here, outside uaplan, plans through the
Python API; the members uaplan ships are checked against finite differences, quadrature of the
dense re-simulation and each other's kernels."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import uaplan
from uaplan import (Bound, Constraint, ControlBound, ControlEffort, FourierBasis, Penalty, Problem, ProblemError,
                    RunningCost, SolverSettings, StateBound, StateSquared, TorqueBound, TorqueEffort, verify)
from uaplan.kernel import compiled_available
from conftest import finite_difference, pr_robot, rr_robot

compiled = pytest.mark.skipif(not compiled_available(), reason="the compiled kernel is not built")


# ---- members defined outside uaplan -----------------------------------------------------------------
class LinkRate(Constraint):
    """The second link's absolute angular velocity dq_1 + dq_2 of a planar two-link arm within
    limits (a linear combination of two state components: no box bound can say it)."""

    kind = "link_rate"
    state_only = True

    def __init__(self, lower, upper):
        self.lower, self.upper, self.labels = lower, upper, ("link rate",)

    def values(self, x, u, tau=None):
        x = np.asarray(x)
        return (x[..., 1] + x[..., 3])[..., None]

    def jacobians(self, x, u, tau=None):
        dx = np.zeros((1, len(x)))
        dx[0, [1, 3]] = 1.0
        return dx, np.zeros((1, len(u))), None


class Power(Constraint):
    """The shoulder's mechanical power tau_0 dq_a0 (a product of a torque and a state: it chains
    through tau(x, u))."""

    kind = "power"
    needs_torque = True

    def __init__(self, upper):
        self.lower, self.upper, self.labels = -np.inf, upper, ("shoulder power",)

    def values(self, x, u, tau=None):
        return (np.asarray(tau)[..., 0] * np.asarray(x)[..., 1])[..., None]

    def jacobians(self, x, u, tau=None):
        dx, dtau = np.zeros((1, len(x))), np.zeros((1, len(u)))
        dx[0, 1], dtau[0, 0] = tau[0], x[1]
        return dx, np.zeros((1, len(u))), dtau


class Quartic(RunningCost):
    """L = sum_i x_i^4 + (u^T u)^2: a cost with gradients in x and in u."""

    kind = "quartic"

    def value(self, x, u, tau=None):
        return float(np.sum(x**4) + (u @ u) ** 2)

    def derivatives(self, x, u, tau=None):
        return self.value(x, u), 4.0 * x**3, 4.0 * (u @ u) * u, None


def rr_problem(bounds=(), **settings):
    settings = {"gamma": 0.5, "steps": 200, **settings}
    return Problem(rr_robot(0.0), [0, 0, np.pi / 4, 0], [0, 0, -np.pi / 4, 0], FourierBasis(4, 2.0), list(bounds),
                   settings=SolverSettings(**settings))


def test_a_constraint_defined_outside_uaplan_plans_and_is_verified():
    """The toy constraint binds (the free plan leaves its limit), plans on the Python kernel by
    itself, and the dense re-simulation reports it held; with kernel: compiled it is refused by name."""
    free = uaplan.plan(rr_problem())
    assert free.success
    reached = LinkRate(-np.inf, np.inf).values(free.verification.x, None).max()
    toy = LinkRate(-np.inf, 0.9 * reached)
    problem = rr_problem([toy])
    assert problem.end_point_map().kernel == "python"
    result = uaplan.plan(problem)
    assert result.success, result.message
    (report,) = result.verification.bounds
    assert report.label == "link rate" and report.held and report.maximum < toy.upper
    assert report.maximum == pytest.approx(toy.values(result.verification.x, None).max())
    if compiled_available():
        with pytest.raises(ProblemError, match="LinkRate") as info:
            problem.with_settings(kernel="compiled").end_point_map()
        assert info.value.argument == "settings.kernel"


def test_a_cost_defined_outside_uaplan_regularizes_the_penalty_row_and_plans():
    """The cost family's member as the regularizer of (11): its integral and gradient in the
    end-point map match quadrature and finite differences, and the plan converges and verifies."""
    problem = Problem(rr_robot(0.0), [0, 0, np.pi / 4, 0], [0, 0, -np.pi / 4, 0], FourierBasis(4, 2.0),
                      [StateBound(1, -3.0, 3.0, "shoulder.velocity")], settings=SolverSettings(steps=200),
                      regularizer=Quartic())
    epm = problem.end_point_map()
    assert epm.kernel == "python"
    lam = np.random.default_rng(3).normal(scale=0.5, size=problem.parameter_size)
    traj = epm(lam, jacobian=True)
    fd = finite_difference(lambda v: epm(v).costs, lam)
    np.testing.assert_allclose(traj.cost_gradients, fd, rtol=0, atol=1e-6 * max(1.0, np.abs(fd).max()))
    dense = epm.__class__(problem.system, problem.basis, problem.start, 4000, problem.penalty,
                          costs=[Quartic()], kernel="python")(lam)
    rates = np.array([Quartic().value(x, u) for x, u in zip(dense.x, dense.u)])
    assert traj.costs[0] == pytest.approx(np.trapezoid(rates, dense.t), rel=1e-3)
    result = uaplan.plan(problem)
    assert result.success, result.message


def test_a_generic_member_computes_what_the_box_bound_does():
    """A state bound written as a toy constraint (no compiled form, the generic penalty path)
    plans exactly as the StateBound on the same (Python) kernel."""

    class Component(Constraint):
        kind, state_only = "component", True

        def __init__(self, index, lower, upper):
            self.index, self.lower, self.upper, self.labels = index, lower, upper, ("component",)

        def values(self, x, u, tau=None):
            return np.asarray(x)[..., self.index: self.index + 1]

        def jacobians(self, x, u, tau=None):
            dx = np.zeros((1, len(x)))
            dx[0, self.index] = 1.0
            return dx, np.zeros((1, len(u))), None

    a = uaplan.plan(rr_problem([StateBound(1, -3.0, 3.0, "v")], kernel="python"))
    b = uaplan.plan(rr_problem([Component(1, -3.0, 3.0)], kernel="python"))
    assert a.success and b.iterations == a.iterations
    np.testing.assert_allclose(b.lam, a.lam, rtol=0, atol=1e-10)


def test_generic_penalty_gradient_chains_through_the_torques(rng):
    robot = rr_robot(0.1)
    system = uaplan.ControlSystem(robot)
    penalty = Penalty([Power(0.05), LinkRate(-0.3, 0.2), TorqueBound(0, -0.5, 0.4, "t")], 20.0,
                      robot.state_dim, robot.m)
    assert penalty.needs_torque and penalty.python_only() == list(penalty.constraints[:2])
    for _ in range(4):
        x, u = rng.normal(size=robot.state_dim), rng.normal(size=robot.m)
        tau, dtau_dx, dtau_du = system.torque_and_jacobians(x, u)
        value, gx, gu = penalty.value_and_gradient(x, u, tau, dtau_dx, dtau_du)

        def rate(x_, u_):
            return penalty.value(x_, u_, system.torque(x_, u_))

        assert value == pytest.approx(rate(x, u), rel=1e-12)
        np.testing.assert_allclose(gx, finite_difference(lambda y: rate(y, u), x), atol=1e-6)
        np.testing.assert_allclose(gu, finite_difference(lambda w: rate(x, w), u), atol=1e-6)


# ---- the shipped cost members -------------------------------------------------------------------------
COSTS = [StateSquared(), ControlEffort(), ControlEffort([2.5]), TorqueEffort(), TorqueEffort([0.3])]


def _pr_problem(kernel="python", steps=120):
    bounds = [StateBound(0, -0.3, 0.3, "cart"), TorqueBound(0, -0.6, 0.6, "force")]
    return Problem(pr_robot(0.02), [0, 0, -np.pi / 2, 0], [0, 0, np.pi / 2, 0], FourierBasis(2, 1.0), bounds,
                   settings=SolverSettings(steps=steps, kernel=kernel, integrator="rk6"))


def _map(problem, costs, steps=None):
    return uaplan.EndPointMap(problem.system, problem.basis, problem.start, steps or problem.settings.steps,
                              problem.penalty, uaplan.integrators.INTEGRATORS[problem.settings.integrator],
                              problem.settings.kernel, costs=costs)


def test_cost_gradients_match_finite_differences_with_state_sensitivity(rng):
    problem = _pr_problem()
    epm = _map(problem, COSTS)
    lam = rng.normal(scale=0.6, size=problem.parameter_size)
    x0 = np.asarray(problem.start) + rng.normal(scale=0.05, size=4)
    traj = epm(lam, jacobian=True, x0=x0, state_sensitivity=True)
    fd = finite_difference(lambda v: epm(v[4:], x0=v[:4]).costs, np.concatenate((x0, lam)))
    np.testing.assert_allclose(traj.cost_gradients, fd, rtol=0, atol=2e-7 * max(1.0, np.abs(fd).max()))


def test_cost_integrals_match_quadrature_of_the_dense_re_simulation(rng):
    """Each integral against the trapezoid rule on scipy's re-simulated motion (x, u = P(t)
    lambda, tau by the feedback law (3)), an independent integration of the same integrand."""
    problem = _pr_problem(steps=800)
    lam = rng.normal(scale=0.6, size=problem.parameter_size)
    traj = _map(problem, COSTS)(lam)
    dense = verify(problem, lam, method="scipy")
    u = problem.basis.values(dense.t) @ lam.reshape(1, -1).T
    tau = np.array([problem.system.torque(x, v) for x, v in zip(dense.x, u)])
    for cost, value in zip(COSTS, traj.costs):
        assert value == pytest.approx(np.trapezoid(cost.values(dense.x, u, tau), dense.t), rel=1e-5), cost


@compiled
def test_compiled_cost_integrals_and_gradients_equal_the_python_kernel(rng):
    problem = _pr_problem()
    lam = rng.normal(scale=0.6, size=problem.parameter_size)
    a = _map(problem.with_settings(kernel="compiled"), COSTS)
    b = _map(problem, COSTS)
    assert a.kernel == "compiled" and b.kernel == "python"
    ta, tb = a(lam, jacobian=True), b(lam, jacobian=True)
    np.testing.assert_allclose(ta.costs, tb.costs, rtol=1e-12)
    np.testing.assert_allclose(ta.cost_gradients, tb.cost_gradients, rtol=0,
                               atol=1e-11 * np.abs(tb.cost_gradients).max())
    np.testing.assert_allclose(a(lam).costs, ta.costs, rtol=1e-14)


def test_a_cost_the_kernel_lacks_runs_in_python_or_is_refused():
    problem = _pr_problem(kernel="auto")
    assert _map(problem, [Quartic()]).kernel == "python"
    if compiled_available():
        assert _map(problem, COSTS).kernel == "compiled"
        with pytest.raises(ProblemError, match="Quartic"):
            _map(problem.with_settings(kernel="compiled"), [StateSquared(), Quartic()])


# ---- the members' own contract --------------------------------------------------------------------------
def test_bound_makes_the_member_of_its_kind_and_keeps_its_value_semantics():
    assert type(Bound(0, -1, 1, "x")) is StateBound
    assert type(Bound(0, -1, 1, "u", "control")) is ControlBound
    torque = Bound(0, None, 2.0, "t", kind="torque")
    assert type(torque) is TorqueBound and torque.lower == -np.inf and torque.needs_torque
    assert torque == TorqueBound(0, None, 2.0, "t") and torque != ControlBound(0, None, 2.0, "t")
    assert len({torque, TorqueBound(0, None, 2.0, "t")}) == 1
    for member in (torque, StateBound(3, -1, 1, "w"), ControlEffort([1.0, 2.0]), TorqueEffort(), StateSquared()):
        assert pickle.loads(pickle.dumps(member)) == member
    with pytest.raises(AttributeError):
        torque.upper = 5.0
    with pytest.raises(ProblemError, match="kind"):
        StateBound(0, -1, 1, "x", kind="torque")


def test_members_are_checked_against_the_problem():
    with pytest.raises(ProblemError, match="active joint index") as info:
        rr_problem([ControlBound(1, -1, 1, "u")])
    assert info.value.argument == "bounds[0]"
    with pytest.raises(ProblemError, match="not strictly inside") as info:
        rr_problem([LinkRate(0.5, np.inf)])  # the arm starts at rest: its link rate 0 is outside
    with pytest.raises(ProblemError, match="2 weights for 1 active"):
        Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, -0.5, 0], FourierBasis(2, 1.0), regularizer=ControlEffort([1, 2]))
    with pytest.raises(ProblemError, match="running cost") as info:
        Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, -0.5, 0], FourierBasis(2, 1.0), regularizer="x^T x")
    assert info.value.argument == "regularizer"
    for weights in ([0.0], [-1.0], ["a"], [np.nan], []):
        with pytest.raises(ProblemError, match="weights"):
            ControlEffort(weights)
    with pytest.raises(ProblemError, match="weights.wrist"):
        TorqueEffort.by_joint(rr_robot(), {"wrist": 2.0})
    assert TorqueEffort.by_joint(rr_robot(), {"shoulder": 2.0}) == TorqueEffort([2.0])
