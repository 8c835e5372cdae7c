"""Multiple shooting: the lifted map's exact Jacobian, and plans that start on it."""

import os

import numpy as np
import pytest
from conftest import EXAMPLES, finite_difference, pr_robot

from uaplan import Bound, FourierBasis, Problem, SolverSettings, load_task, plan
from uaplan.shooting import ShootingMap


def lifted_problem(kernel):
    bounds = [Bound(0, -0.05, 0.05, "cart"), Bound(0, -0.5, 0.5, "force", "torque"), Bound(0, -2, 2, "u", "control")]
    settings = SolverSettings(steps=90, kernel=kernel, segments=3)
    return Problem(pr_robot(0.02), [0, 0, -np.pi / 2, 0], [0.02, 0, np.pi / 2, 0], FourierBasis(3, 1.0), bounds,
                   settings=settings)


@pytest.mark.parametrize("kernel", ["python", "compiled"])
def test_lifted_jacobian_is_the_derivative_of_the_lifted_map(kernel, rng):
    from uaplan.kernel import compiled_available

    if kernel == "compiled" and not compiled_available():
        pytest.skip("compiled kernel not built")
    problem = lifted_problem(kernel)
    shooting = ShootingMap(problem, 3)
    assert shooting.size == 7 + 2 * 4
    lam = rng.normal(scale=0.7, size=7)
    reference = problem.end_point_map()(lam)
    z = shooting.initial_point(lam, reference)
    z[7:] += rng.normal(scale=0.05, size=8)  # nodes off the motion: the defects are not zero
    ev = shooting(z, jacobian=True)
    assert ev.penalty > 1e-3 and np.abs(ev.defects).max() > 1e-3

    def outputs(v):
        e = shooting(v)
        return np.concatenate((e.defects, e.final_state, [e.penalty, e.costs[0]]))

    J = np.vstack((ev.defect_jacobian, ev.jacobian, ev.penalty_gradient, ev.cost_gradients[0]))
    np.testing.assert_allclose(J, finite_difference(outputs, z, h=1e-6), rtol=0, atol=3e-7 * max(1.0, np.abs(J).max()))


def test_consistent_nodes_reproduce_single_shooting(rng):
    problem = lifted_problem("auto")
    shooting = ShootingMap(problem, 3)
    lam = rng.normal(scale=0.5, size=7)
    single = ShootingMap(problem, 1)(lam)
    # nodes where the single-shooting motion passes: no defects, the same end point and penalty
    z = shooting.initial_point(lam, problem.with_settings(steps=90).end_point_map()(lam))
    (whole,) = ShootingMap(problem, 1).maps[0]
    nodes = whole(lam).x[[30, 60]]
    z[7:] = nodes.ravel()
    lifted = shooting(z)
    np.testing.assert_allclose(lifted.defects, 0.0, atol=1e-12)
    np.testing.assert_allclose(lifted.final_state, single.final_state, atol=1e-12)
    assert lifted.penalty == pytest.approx(single.penalty, rel=1e-10)


def test_condensed_jacobian_on_the_motion_is_the_single_shooting_jacobian(rng):
    problem = lifted_problem("auto")
    shooting = ShootingMap(problem, 3)
    lam = rng.normal(scale=0.5, size=7)
    single = ShootingMap(problem, 1)(lam, jacobian=True)
    z = shooting.initial_point(lam, None)
    z[7:] = single.trajectory.x[[30, 60]].ravel()  # the nodes on lambda's own motion
    condensed = shooting.condensed_jacobian(shooting(z, jacobian=True))
    np.testing.assert_allclose(condensed, single.jacobian, rtol=0, atol=1e-10 * np.abs(single.jacobian).max())


def test_condensed_jacobian_holds_the_defects(rng):
    # off the motion: the derivative of x(T) when each node moves so that its defect stays put,
    # s_i = x_i(t_i; s_(i-1), lambda) - d_i, node after node
    problem = lifted_problem("auto")
    shooting = ShootingMap(problem, 3)
    lam = rng.normal(scale=0.5, size=7)
    z = shooting.initial_point(lam, None)
    z[7:] += rng.normal(scale=0.05, size=8)
    base = shooting(z, jacobian=True)
    held = base.defects.reshape(2, 4)

    def end_point(parameters):
        x = np.asarray(problem.start, float)
        for i, (segment,) in enumerate(shooting.maps):
            x = segment(parameters, x0=x).final_state
            if i < 2:
                x = x - held[i]
        return x

    np.testing.assert_allclose(shooting.condensed_jacobian(base), finite_difference(end_point, lam, h=1e-6),
                               rtol=0, atol=1e-6 * np.abs(base.jacobian).max())


def test_straight_line_nodes_for_a_state_goal():
    problem = lifted_problem("auto")
    shooting = ShootingMap(problem, 4)
    z = shooting.initial_point(problem.initial, problem.end_point_map()(problem.initial))
    _, nodes = shooting.split(z)
    np.testing.assert_allclose(nodes[2], problem.start + 0.5 * (problem.goal - problem.start))


def test_multiple_shooting_plans_the_swing_up_in_a_few_iterations():
    problem = load_task(os.path.join(EXAMPLES, "pr_frictionless.yaml")).problem
    single = plan(problem.with_settings(integrator="rk8", steps=40))
    lifted = plan(problem.with_settings(integrator="rk8", steps=40, segments=4))
    assert single.success and lifted.success, lifted.message
    assert lifted.iterations <= 12 < single.iterations  # 7 against 59
    assert not lifted.handed_over and lifted.discretization == "rk8 x 40 steps, 4 segments"
    v = lifted.verification
    assert v.terminal_error < 1e-6 and v.bounds_held
    np.testing.assert_allclose(v.x[-1], problem.goal, atol=1e-6)
    assert np.all(np.diff(lifted.error_norms[-3:]) < 0)  # it ends converging


def test_multiple_shooting_with_a_task_space_goal_starts_on_lambda0s_motion():
    problem = load_task(os.path.join(EXAMPLES, "rr_reach.yaml")).problem.with_settings(segments=2)
    result = plan(problem)
    assert result.success, result.message
    assert result.verification.terminal_error < 1e-6


def test_segments_must_be_a_positive_integer():
    from uaplan import ProblemError

    for bad in (0, 65, 2.0):
        with pytest.raises(ProblemError, match="segments") as info:
            SolverSettings(segments=bad)
        assert info.value.argument == "segments"


def test_nodes_whose_motion_is_not_finite_hand_over_to_single_shooting():
    from uaplan.planner import ImbalancedJacobianPlanner

    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(integrator="rk8", steps=40)
    single = plan(problem)
    planner = ImbalancedJacobianPlanner(problem.with_settings(segments=3))
    nodes = planner.shooting_map.initial_point

    def unbounded(lam, trajectory):
        z = nodes(lam, trajectory)
        z[len(lam):] = np.inf  # the segments start nowhere
        return z

    planner.shooting_map.initial_point = unbounded
    result = planner.solve()
    assert result.success and result.iterations == single.iterations
    np.testing.assert_allclose(result.lam, single.lam, atol=1e-12)


def _handover(problem, single):
    """The lifted run of ``problem`` on 4 segments: (its result, the index of its hand-over in the
    history); after the hand-over the history is ``single``'s, step for step."""
    lifted = plan(problem.with_settings(segments=4))
    assert single.success and lifted.success, lifted.message
    restarts = np.flatnonzero(lifted.step_sizes == 0)
    assert len(restarts) == 2  # lambda0 of the lifted map, then lambda0 of single shooting
    handover = restarts[1]
    np.testing.assert_allclose(lifted.error_norms[handover:], single.error_norms, rtol=1e-9)
    np.testing.assert_allclose(lifted.lam, single.lam, atol=1e-12)
    assert lifted.iterations == handover - 1 + single.iterations
    assert lifted.handed_over and not single.handed_over
    assert lifted.discretization.endswith("4 segments, handed over to single shooting")
    return lifted, handover


def test_a_crawling_lifted_iteration_hands_over_to_single_shooting_from_lambda0():
    # the acrobot swing-up: multiple shooting creeps at step factors of 0.008-0.03
    from uaplan.handover import CRAWL_STEP, CRAWL_WINDOW

    problem = load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem
    lifted, handover = _handover(problem, plan(problem))
    assert handover - 1 >= CRAWL_WINDOW and np.median(lifted.step_sizes[handover - CRAWL_WINDOW:handover]) < CRAWL_STEP
    assert handover < 20  # not the patience's 100


def test_a_lifted_iteration_without_progress_hands_over_after_its_patience(monkeypatch):
    import uaplan.handover

    monkeypatch.setattr(uaplan.handover, "CRAWL_STEP", 0.0)  # the crawl rule off: the stall rule alone
    problem = load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem
    _, handover = _handover(problem, plan(problem))
    assert handover > uaplan.handover.LIFTED_PATIENCE


def _two_passive_bspline(knots: int, speed: float):
    """The issue's crawl: the two-passive arm on a B-spline basis with every velocity bounded."""
    import yaml

    from uaplan import task_from_mapping

    with open(os.path.join(EXAMPLES, "rrr_two_passive.yaml")) as f:
        data = yaml.safe_load(f)
    data["control"] = {"basis": "bspline", "knots": knots}
    data["bounds"] = [{"joint": j, "quantity": "velocity", "lower": -speed, "upper": speed}
                      for j in ("shoulder", "elbow", "wrist")]
    return task_from_mapping(data, base_dir=EXAMPLES).problem.with_settings(integrator="rk8", steps=150)


@pytest.mark.slow
def test_the_crawl_rule_ends_a_creeping_lifted_run_early_and_spares_one_that_recovers(monkeypatch):
    import uaplan.handover

    creeping = _two_passive_bspline(6, 10.0)
    single = plan(creeping)
    lifted, handover = _handover(creeping, single)
    assert handover < 25 and lifted.iterations < single.iterations + 25  # 37 against 25
    monkeypatch.setattr(uaplan.handover, "CRAWL_STEP", 0.0)
    slow, patience = _handover(creeping, single)
    assert patience > uaplan.handover.LIFTED_PATIENCE and slow.iterations > lifted.iterations + 75  # 136
    monkeypatch.undo()
    # 9 knots, |v| <= 8: the lifted steps dip to 0.03-0.06 and recover; single shooting fails
    recovering = plan(_two_passive_bspline(9, 8.0).with_settings(segments=4))
    assert recovering.success and np.count_nonzero(recovering.step_sizes == 0) == 1  # no hand-over


# ---- grids in pieces (the automatic grid that follows the motion) -------------------------------
@pytest.mark.parametrize("kernel", ["python", "compiled"])
def test_a_grid_in_uneven_pieces_is_differentiated_by_the_chain_rule(kernel, rng):
    """Single shooting over pieces of 10, 35, 20 and 25 steps: the end point is the pieces' own
    maps run one after the other, and the chained sensitivities (end point, penalty, costs) are
    the finite differences of the map."""
    from uaplan.kernel import compiled_available

    if kernel == "compiled" and not compiled_available():
        pytest.skip("compiled kernel not built")
    problem = lifted_problem(kernel).with_settings(pieces=(10, 35, 20, 25), segments=1)
    assert problem.settings.steps == 90
    shooting = ShootingMap(problem, 1)
    assert shooting.pieces == (10, 35, 20, 25) and shooting.steps == 90
    lam = rng.normal(scale=0.7, size=7)
    ev = shooting(lam, jacobian=True)
    assert ev.penalty > 1e-3
    x, cuts = np.asarray(problem.start, float), np.linspace(0.0, 1.0, 5)
    for n, a, b in zip((10, 35, 20, 25), cuts[:-1], cuts[1:]):
        x = problem.end_point_map(n, a, b)(lam, x0=x).final_state
    np.testing.assert_allclose(ev.final_state, x, rtol=0, atol=1e-13)
    assert len(ev.trajectory.t) == 91 and np.all(np.diff(ev.trajectory.t) > 0)

    def outputs(v):
        e = shooting(v)
        return np.concatenate((e.final_state, [e.penalty, e.costs[0]]))

    J = np.vstack((ev.jacobian, ev.penalty_gradient, ev.cost_gradients[0]))
    np.testing.assert_allclose(J, finite_difference(outputs, lam, h=1e-6), rtol=0, atol=3e-7 * max(1.0, np.abs(J).max()))


def test_a_chain_started_from_a_node_is_differentiated_in_the_node_too(rng):
    """The chain's columns for its start state (a segment after the first): finite differences
    in (x0, lambda)."""
    from uaplan.shooting import chained

    problem = lifted_problem("python")
    maps = [problem.end_point_map(n, a, b) for n, a, b in ((7, 0.2, 0.4), (12, 0.4, 0.7), (9, 0.7, 1.0))]
    x0, lam = np.array([0.01, 0.1, -1.0, 0.5]), rng.normal(scale=0.7, size=7)
    part = chained(maps, lam, x0, True, True, None)

    def outputs(v):
        p = chained(maps, v[4:], v[:4], False, False, None)
        return np.concatenate((p.final_state, [p.penalty, p.costs[0]]))

    J = np.vstack((part.jacobian, part.penalty_gradient, part.cost_gradients[0]))
    assert J.shape == (6, 4 + 7)
    np.testing.assert_allclose(J, finite_difference(outputs, np.concatenate((x0, lam)), h=1e-6), rtol=0,
                               atol=3e-7 * max(1.0, np.abs(J).max()))


def test_even_pieces_are_the_whole_grid():
    """Chained even pieces are the grid in one (which is why a map runs them as one)."""
    from uaplan.shooting import chained

    problem = lifted_problem("python").with_settings(segments=1)
    lam = np.linspace(-0.5, 0.5, 7)
    whole = ShootingMap(problem, 1)(lam, jacobian=True)
    maps = [problem.end_point_map(30, a, b) for a, b in ((0.0, 1 / 3), (1 / 3, 2 / 3), (2 / 3, 1.0))]
    pieces = chained(maps, lam, np.asarray(problem.start, float), True, False, None)
    assert len(ShootingMap(problem.with_settings(pieces=(30, 30, 30)), 1).maps[0]) == 1
    for a, b in ((whole.final_state, pieces.final_state), (whole.jacobian, pieces.jacobian),
                 (whole.penalty_gradient, pieces.penalty_gradient), (whole.trajectory.x, pieces.x)):
        np.testing.assert_allclose(a, b, rtol=1e-11, atol=1e-13)


def test_pieces_are_one_per_segment_or_all_on_one():
    problem = lifted_problem("python")
    with pytest.raises(ValueError, match="one per segment or all on one"):
        ShootingMap(problem, 2, steps=(30, 30, 30))
    assert [len(segment) for segment in ShootingMap(problem, 3, steps=(30, 20, 40)).maps] == [1, 1, 1]


def test_pieces_on_a_free_horizon_scale_with_t():
    """The time-optimal swing-up (T an unknown) on uneven pieces: the chained sensitivities,
    d/dT included, are the map's finite differences."""
    import yaml

    from uaplan import task_from_mapping
    from uaplan.discretization import unpinned

    with open(os.path.join(EXAMPLES, "pr_min_time.yaml")) as f:
        problem = task_from_mapping(unpinned(yaml.safe_load(f)), base_dir=EXAMPLES).problem
    assert problem.free_horizon is not None
    shooting = ShootingMap(problem.with_settings(pieces=(7, 15, 10, 8), segments=1, automatic=True), 1)
    z = np.asarray(problem.initial_plan, float) + 0.1
    ev = shooting(z, jacobian=True)
    assert ev.jacobian.shape[1] == z.size  # lambda and T

    def outputs(v):
        e = shooting(v)
        return np.append(e.final_state, e.penalty)

    J = np.vstack((ev.jacobian, ev.penalty_gradient))
    np.testing.assert_allclose(J, finite_difference(outputs, z, h=1e-6), rtol=0, atol=3e-7 * max(1.0, np.abs(J).max()))


def test_the_crawl_rule_hands_a_frame_goals_creeping_lifted_run_over_as_soon_as_its_window_is_full():
    """The two-link reach of a frame goal (automatic settings): its lifted steps drop to 0.016 from
    the third on and recover only slowly (88 lifted iterations without the rule, where single
    shooting from lambda0 takes 9); the rule hands over once its window holds the crawl (after 5
    iterations on a window of 5; on 8 it waited for 28, 37 iterations in all)."""
    from uaplan.handover import CRAWL_STEP, CRAWL_WINDOW

    result = plan(load_task(os.path.join(EXAMPLES, "rr_reach.yaml")).problem)
    assert result.success and result.handed_over, result.message
    restarts = np.flatnonzero(result.step_sizes == 0)
    assert len(restarts) == 2
    lifted = result.step_sizes[1:restarts[1]]
    assert CRAWL_WINDOW <= len(lifted) <= 2 * CRAWL_WINDOW
    assert np.median(lifted[-CRAWL_WINDOW:]) < CRAWL_STEP
    assert result.iterations < 20
