"""The automatic discretization (uaplan/discretization.py): who chooses, what is chosen, how the
grid follows the motion, and that every shipped example plans without its discretization keys."""

import os

import numpy as np
import pytest
import yaml

from conftest import EXAMPLES
from uaplan import FourierBasis, Problem, SolverSettings, load_task, plan, task_from_mapping, verify
from uaplan.discretization import (AUTOMATIC, AUTOMATIC_STAGES, KEYS, PINNED, GridCheck, automatic_steps, describe,
                                   unpinned)
from uaplan.errors import ProblemError
from uaplan.obstacle_growth import growing
from uaplan.planner import ImbalancedJacobianPlanner
from uaplan.result import RESULT_SAMPLES
from uaplan.shooting import ShootingMap

RESTARTS = {"rr_friction_restarts.yaml": 4}
TASKS = sorted(n for n in os.listdir(EXAMPLES) if n.endswith(".yaml"))
#: The obstacle examples planned here without their keys (rr_post.yaml and ur5_table_crate.yaml
#: also without grow_obstacles, which they do not name: uaplan grows their obstacles itself).
OBSTACLE_TASKS = ["obstacles/rrr_gap.yaml", "obstacles/rr_post.yaml", "obstacles/ur5_table_crate.yaml"]


def stripped(name: str) -> dict:
    """The example's task with its discretization keys removed."""
    with open(os.path.join(EXAMPLES, name)) as f:
        return unpinned(yaml.safe_load(f))


def test_unpinned_removes_the_discretization_keys_and_nothing_else():
    task = {"horizon": 1.0, "solver": {"steps": 40, "integrator": "rk8", "segments": 4, "kernel": "auto",
                                       "gamma": 0.15}}
    assert unpinned(task) == {"horizon": 1.0, "solver": {"gamma": 0.15}}
    assert unpinned({"horizon": 1.0, "solver": {"steps": 40}}) == {"horizon": 1.0}
    assert task["solver"]["steps"] == 40  # the input is left alone


# ---- who chooses ------------------------------------------------------------------------------
def test_no_discretization_key_is_automatic_and_any_key_pins_todays_defaults():
    auto = SolverSettings()
    assert auto.automatic and {k: getattr(auto, k) for k in KEYS} == AUTOMATIC
    for key, value in (("steps", 1000), ("integrator", "rk8"), ("segments", 2), ("kernel", "python")):
        pinned = SolverSettings(**{key: value})
        assert not pinned.automatic
        assert {k: getattr(pinned, k) for k in KEYS} == {**PINNED, key: value}
    # other settings do not pin
    assert SolverSettings(gamma=0.2, tolerance=1e-7, max_iterations=50).automatic


def test_replace_pins_as_the_constructor_would():
    auto = SolverSettings(gamma=0.3)
    assert auto.replace(steps=60) == SolverSettings(gamma=0.3, steps=60)  # rk4 x 60, single shooting
    assert auto.replace(gamma=0.4).automatic  # not a discretization key
    pinned = SolverSettings(integrator="rk8", steps=40, segments=4)
    assert pinned.replace(steps=80) == SolverSettings(integrator="rk8", steps=80, segments=4)
    assert auto.replace(steps=80, automatic=True).automatic  # the planner's own refinement


def test_uaplan_grows_the_obstacles_only_where_it_chooses_and_none_are_named():
    assert SolverSettings().grow_obstacles is None and SolverSettings().obstacle_stages == AUTOMATIC_STAGES
    assert SolverSettings(steps=60).obstacle_stages == 0  # pinned: today's single stage
    assert SolverSettings(grow_obstacles=0).obstacle_stages == 0  # named: as named
    assert SolverSettings(steps=60, grow_obstacles=5).obstacle_stages == 5
    assert SolverSettings(grow_obstacles=2).replace(steps=60).obstacle_stages == 2
    assert SolverSettings().replace(steps=60).obstacle_stages == 0  # pins as the constructor would
    for bad in (-1, 21, 2.5, True, "3"):
        with pytest.raises(ProblemError) as info:
            SolverSettings(grow_obstacles=bad)
        assert info.value.argument == "grow_obstacles"


def test_the_automatic_obstacle_growth_is_planned_and_said(tmp_path, capsys):
    """rr_post without its keys: planned in AUTOMATIC_STAGES stages, each before the last from
    lambda0 or its predecessor's plan, and the summary says the choice was uaplan's."""
    from uaplan.cli import main

    base = os.path.join(EXAMPLES, "obstacles")
    problem = task_from_mapping(stripped("obstacles/rr_post.yaml"), base_dir=base).problem
    assert growing(problem) and problem.settings.obstacle_stages == AUTOMATIC_STAGES
    pinned = load_task(os.path.join(base, "rr_post.yaml")).problem
    assert pinned.settings.obstacle_stages == 0 and not growing(pinned)
    data = stripped("obstacles/rr_post.yaml")
    data["robot"]["urdf"] = os.path.normpath(os.path.join(base, data["robot"]["urdf"]))
    (tmp_path / "rr_post.yaml").write_text(yaml.safe_dump(data))
    assert main(["check", str(tmp_path / "rr_post.yaml")]) == 0
    out = capsys.readouterr().out
    assert f"obstacle growth: {AUTOMATIC_STAGES} stages, from the plan without the obstacles (automatic" in out


def test_a_grid_in_pieces_is_validated_and_replaced_as_a_whole():
    s = SolverSettings(steps=90, pieces=(10, 50, 30))
    assert s.pieces == (10, 50, 30) and describe(s) == "rk4 x 90 steps (10+50+30), single shooting"
    assert s.replace(steps=60).pieces is None  # new steps, shared out evenly
    assert s.replace(pieces=(20, 20, 20)).steps == 60
    auto = SolverSettings().replace(pieces=(10, 10, 10, 30))
    assert auto.steps == 60 and auto.automatic and auto.integrator == "rk8"  # pieces do not pin
    for bad, reason in (([10, 30], "tuple"), ((), "tuple"), ((10, 0), "pieces"), ((10, 2.5), "pieces"),
                        ((40, 41), "sum to steps"), ((20, 20), "one per segment")):
        with pytest.raises(ProblemError, match=reason) as info:
            SolverSettings(steps=80 if reason == "sum to steps" else 40, pieces=bad,
                           segments=4 if reason == "one per segment" else 1)
        assert info.value.argument == "pieces"


def test_the_acrobots_automatic_grid_follows_its_motion():
    """The swing-up is violent at its end: the automatic grid puts most of its steps there, plans
    on fewer steps than the tuned even 600, and verifies."""
    problem = task_from_mapping(stripped("acrobot_swing_up.yaml"), base_dir=EXAMPLES).problem
    result = plan(problem)
    assert result.success, result.message
    pieces = result.problem.settings.pieces
    assert pieces is not None and pieces[-1] > 2 * pieces[0] and sum(pieces) < 600
    assert "+".join(str(n) for n in pieces) in result.discretization


def test_automatic_must_be_a_bool():
    with pytest.raises(ProblemError, match="True or False") as info:
        SolverSettings(automatic="yes")
    assert info.value.argument == "automatic"


def test_a_task_file_that_names_steps_still_gets_rk4_single_shooting(tmp_path):
    data = stripped("rr_friction.yaml")
    data["solver"] = {"steps": 1000}
    s = task_from_mapping(data, base_dir=EXAMPLES).problem.settings
    assert (s.integrator, s.steps, s.segments, s.kernel, s.automatic) == ("rk4", 1000, 1, "auto", False)
    s = task_from_mapping(stripped("rr_friction.yaml"), base_dir=EXAMPLES).problem.settings
    assert (s.integrator, s.steps, s.segments, s.automatic) == ("rk8", 40, 4, True)


def test_the_automatic_grid_sees_every_basis_function():
    robot = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.robot
    problem = Problem(robot, np.zeros(4), [0, 0, 0.5, 0], FourierBasis(30, 2.0))  # 61 functions
    assert problem.settings.steps == automatic_steps(61, 4) == 124 and problem.settings.automatic
    with pytest.raises(ProblemError, match="at least the 61 basis functions"):
        Problem(robot, np.zeros(4), [0, 0, 0.5, 0], FourierBasis(30, 2.0), settings=SolverSettings(steps=40))


# ---- the grid's check -------------------------------------------------------------------------
def test_the_check_estimates_the_grids_own_error_and_asks_for_the_steps_it_needs():
    """At the acrobot's plan, against the true end-point error of an N-step grid (the dense
    re-simulation's end state): the half-grid estimate says "refine" exactly where that error
    exceeds a tenth of the tolerance, is within a factor 15 of it where the grids are in their
    asymptotic regime (300 steps on), and the growth it asks for would bring it to the aim."""
    task = load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml"))
    lam = plan(task.problem).lam
    dense = verify(task.problem, lam).x[-1]
    aim = 0.1 * task.problem.settings.tolerance
    for steps in (80, 150, 300, 600, 1200):
        problem = task.problem.with_settings(steps=steps, automatic=True)
        planner = ImbalancedJacobianPlanner(problem)
        shooting = ShootingMap(problem, 1)
        evaluation = shooting(lam)
        true = float(np.linalg.norm(evaluation.final_state - dense))
        assert shooting.pieces == (-(-steps // 4),) * 4  # the automatic grid's four pieces
        half = ShootingMap(problem, 1, steps=tuple(n // 2 for n in shooting.pieces))(lam)
        estimate = float(np.linalg.norm(half.final_state - evaluation.final_state)) / (2.0 ** 8 - 1.0)
        assert (estimate > aim) == (true > aim), (steps, true, estimate)
        if steps >= 300:
            assert true / 15 < estimate < 15 * true, (steps, true, estimate)
        growth = GridCheck(planner).growth(shooting, lam, evaluation)
        if estimate > aim:
            # each piece's own error: the piece on half its steps from where the motion enters it
            x, cuts, ends = evaluation.trajectory.x, np.linspace(0.0, 3.0, 5), np.cumsum([0] + list(shooting.pieces))
            local = np.array([np.linalg.norm(problem.end_point_map(n // 2, a, b)(lam, x0=x[i]).final_state - x[j])
                              for n, a, b, i, j in zip(shooting.pieces, cuts[:-1], cuts[1:], ends[:-1], ends[1:])])
            assert growth is not None and all(1.0 <= f <= 16.0 for f in growth) and max(growth) >= 2.0
            assert growth[int(np.argmax(local))] == max(growth)  # the roughest piece grows most
            predicted = sum(share * estimate / f ** 8 for share, f in zip(local / local.sum(), growth))
            assert predicted <= aim * (1 + 1e-9) or 16.0 in growth, (steps, growth, predicted)
            # each piece grows just enough for its share of the estimate to meet a quarter of the aim
            for share, f in zip(local / local.sum(), growth):
                shortfall = share * estimate / (aim / 4)
                assert f == (1.0 if shortfall <= 1.0 else pytest.approx(min(16.0, max(2.0, shortfall ** 0.125))))
            if steps >= 300:  # there the error is the violent end's: only the last piece grows
                assert growth[:3] == (1.0, 1.0, 1.0) and growth[3] >= 2.0, (steps, growth)
        else:
            assert growth is None


def test_a_grid_found_too_coarse_grows_until_the_check_passes_where_it_failed():
    """At the acrobot's plan, 40 automatic steps are far too coarse, and the one growth the check
    asks for there is not enough for the check itself (the estimate of a grid far from its
    asymptotic regime understates its error): the planner's check grows on, by forward passes at
    the same point, until the check passes there, so that no Jacobian is integrated on a grid the
    check refuses.  The grid it ends on is fine by the dense re-simulation's end point too."""
    import math

    task = load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml"))
    lam = plan(task.problem).lam
    dense = verify(task.problem, lam).x[-1]
    planner = ImbalancedJacobianPlanner(task.problem.with_settings(steps=40, automatic=True))
    coarse = planner.end_point_map
    once = GridCheck(planner).growth(coarse, lam, coarse(lam))
    assert once is not None
    grown_once = ShootingMap(planner.problem.with_settings(
        pieces=tuple(math.ceil(f * n) for f, n in zip(once, coarse.pieces)), automatic=True), 1)
    assert GridCheck(planner).growth(grown_once, lam, grown_once(lam)) is not None  # one growth: not enough
    finer, at_lam = planner.check_grid(coarse, lam, coarse(lam))
    assert finer is planner.end_point_map and finer.pieces == planner.settings.pieces
    assert np.array_equal(at_lam.final_state, finer(lam).final_state)
    assert sum(finer.pieces) > sum(grown_once.pieces)
    assert GridCheck(planner).growth(finer, lam, finer(lam)) is None
    assert np.linalg.norm(finer(lam).final_state - dense) < 0.1 * task.problem.settings.tolerance


@pytest.mark.parametrize("segments", [1, 4])
def test_the_check_integrates_the_motion_alone_and_judges_as_on_the_whole_problem(segments):
    """The arm past a post, on the automatic grid, at a violent lambda: the check's forward passes
    run on the problem without its clearance bound (compiled where the kernel is built: clearance
    has no compiled form) and ask for exactly the growth the passes on the whole problem, clearance
    penalty and all, ask for."""
    from uaplan.kernel import compiled_available

    problem = task_from_mapping(stripped(os.path.join("obstacles", "rr_post.yaml")),
                                base_dir=os.path.join(EXAMPLES, "obstacles")).problem
    problem = problem.with_settings(segments=segments, automatic=True)
    assert problem.bounds and problem.settings.automatic
    planner = ImbalancedJacobianPlanner(problem)
    shooting = planner.shooting_map if segments > 1 else planner.end_point_map
    lam = np.linspace(-10.0, 10.0, problem.plan_size)  # a fast motion, far from the gentle lambda0
    z = shooting.initial_point(lam, None) if segments > 1 else lam
    evaluation = shooting(z)
    assert evaluation.penalty > 0.0 and shooting.maps[0][0].kernel == "python"

    check = GridCheck(planner)
    motion = check.motion_problem()
    assert not motion.bounds and motion.objective is None and check.motion_problem() is motion
    growth = check.growth(shooting, z, evaluation)
    whole = GridCheck(planner)
    whole.motion_problem = lambda: planner.problem  # the passes on the whole problem
    assert growth is not None and whole.growth(shooting, z, evaluation) == pytest.approx(growth, rel=1e-9)
    coarse = next(iter(check._coarse.values()))
    assert coarse(z).penalty == 0.0
    if compiled_available():
        assert coarse.maps[0][0].kernel == "compiled"


def test_a_step_the_finer_grid_confirms_stands_and_one_cut_short_is_taken_again():
    """The acrobot by automatic single shooting from lambda0: its grid grows three times mid-run.
    The first step, cut to 0.25 on 40 steps where 0.5 is refused there, is taken again from lambda0
    on the finer grid: it is then the tuned 600-step grid's own first step (a full-order grid's
    answer, independent of the automatic one).  A step taken at its first trial whose end point
    the finer grid confirms stands: the iteration goes on from it, lowering the error, where the
    old rule took it again to the same error."""
    problem = task_from_mapping(stripped("acrobot_swing_up.yaml"), base_dir=EXAMPLES).problem
    problem = problem.with_settings(segments=1, automatic=True)
    tuned = []
    plan(load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem.with_settings(max_iterations=1),
         callback=lambda it: tuned.append(it.error_norm))
    records = []
    result = plan(problem, callback=lambda it: records.append((it.steps, it.error_norm, it.trials)))
    assert result.success, result.message
    growths = [k for k in range(1, len(records)) if records[k][0] > records[k - 1][0]]
    assert len(growths) >= 2
    first = growths[0]
    assert records[first - 1][2] > 1  # cut short on the coarse grid: taken again from lambda0
    assert records[first][1] == pytest.approx(tuned[1], rel=1e-3)
    confirmed = [k for k in growths if records[k - 1][2] == 1]
    assert confirmed
    for k in confirmed:  # gone on from: lower than the step that led to the growth, not the same again
        assert records[k][1] < 0.99 * records[k - 1][1], (k, records[k - 1], records[k])


def test_a_pinned_grid_is_never_checked_or_refined_mid_run():
    problem = load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem.with_settings(steps=100)
    steps = set()
    plan(problem.with_settings(max_iterations=15, refinements=0), callback=lambda it: steps.add(it.steps))
    assert steps == {100}


def test_the_grid_follows_a_violent_motion_and_the_plan_verifies():
    problem = task_from_mapping(stripped("acrobot_swing_up.yaml"), base_dir=EXAMPLES).problem
    steps = []
    result = plan(problem, callback=lambda it: steps.append(it.steps))
    assert result.success, result.message
    assert steps[0] == 40 and steps[-1] == result.problem.settings.steps >= 400  # 914 against 600 tuned
    assert steps == sorted(steps)  # only ever finer
    assert result.iterations < 40  # on 40 steps throughout: 695


# ---- the result ------------------------------------------------------------------------------
def test_a_coarse_grids_result_is_sampled_from_the_dense_resimulation():
    problem = task_from_mapping(stripped("pr_friction.yaml"), base_dir=EXAMPLES).problem
    result = plan(problem)
    assert result.success and result.problem.settings.steps < RESULT_SAMPLES
    assert result.t.shape == (RESULT_SAMPLES + 1,) and result.t[0] == 0 and result.t[-1] == result.horizon
    v = result.verification
    rows = np.searchsorted(v.t, result.t)
    np.testing.assert_array_equal(result.t, v.t[rows])
    np.testing.assert_array_equal(result.x, v.x[rows])
    coefficients = result.lam.reshape(problem.robot.m, -1)
    np.testing.assert_allclose(result.u, problem.basis.values(result.t) @ coefficients.T, atol=1e-12)
    assert result.tau.shape == result.u.shape and np.all(np.isfinite(result.tau))
    assert "(automatic)" in result.discretization and "discretization: rk8 x" in result.summary()
    # a fine pinned grid keeps its own samples
    fine = plan(load_task(os.path.join(EXAMPLES, "pr_friction.yaml")).problem)
    assert fine.t.shape == (1001,) and not fine.problem.settings.automatic


def test_the_result_file_records_the_discretization(tmp_path):
    problem = task_from_mapping(stripped("rr_friction.yaml"), base_dir=EXAMPLES).problem
    result = plan(problem)
    result.save(tmp_path / "r.npz")
    with np.load(tmp_path / "r.npz") as saved:
        assert bool(saved["automatic"]) and str(saved["integrator"]) == "rk8"
        assert int(saved["segments"]) == result.problem.settings.segments
        assert int(saved["steps"]) == result.problem.settings.steps
        assert str(saved["discretization"]) == result.discretization


# ---- every example without its keys -----------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("name", TASKS + OBSTACLE_TASKS)
def test_every_example_without_its_discretization_keys_converges_and_verifies(name):
    base = os.path.dirname(os.path.join(EXAMPLES, name))
    problem = task_from_mapping(stripped(name), base_dir=base).problem
    assert problem.settings.automatic
    result = plan(problem, restarts=RESTARTS.get(name, 1))
    assert result.success, f"{name}: {result.message}"
    v = result.verification
    assert v.terminal_error < problem.settings.tolerance and v.bounds_held


def test_a_control_bound_crossed_between_the_grid_points_asks_for_a_finer_grid(rng):
    """u = P(t) lambda needs no integration: against u sampled 100 000 times, the check says
    "crossed" where the limit lies between the grid's maximum and the dense one, and nothing
    where it lies above both."""
    from uaplan import Bound

    base = task_from_mapping(stripped("pr_frictionless.yaml"), base_dir=EXAMPLES).problem
    lam = rng.normal(size=base.parameter_size)
    grid_u = ShootingMap(base, 4)(ShootingMap(base, 4).initial_point(lam, None)).trajectory.u[:, 0]
    dense_u = base.basis.values(np.linspace(0.0, base.horizon, 100_001)) @ lam
    assert dense_u.max() > grid_u.max() + 1e-3  # this lambda peaks between the grid's points
    for upper, crossed in ((0.5 * (grid_u.max() + dense_u.max()), True), (dense_u.max() + 0.1, False)):
        bound = Bound(0, -1e3, upper, "cart.acceleration", kind="control")
        problem = Problem(base.robot, base.start, base.goal, base.basis, [bound], lam)
        planner = ImbalancedJacobianPlanner(problem)
        shooting = planner.shooting_map
        z = shooting.initial_point(lam, None)
        assert GridCheck(planner)._control_bound_crossed_between(z, shooting(z)) is crossed


def test_a_time_optimal_plan_on_its_acceleration_bound_gets_a_grid_that_sees_it():
    problem = task_from_mapping(stripped("pr_min_time.yaml"), base_dir=EXAMPLES).problem
    result = plan(problem)
    assert result.success, result.message
    assert result.refinements == 0 and result.problem.settings.steps >= 80  # 40 steps cross it by 0.06
    (acceleration,) = [b for b in result.verification.bounds if b.label == "cart.acceleration"]
    assert acceleration.held and acceleration.margin < 0.5  # it rides the bound


def test_the_next_initial_guess_keeps_what_the_last_one_learned(monkeypatch):
    """rr_friction_restarts.yaml without its keys: the first guess hands multiple shooting over
    and stalls; the second starts on single shooting, as the pinned task does, and converges in
    as many iterations.  (The plan without the bounds, tried before the random guesses, is left
    out: on the automatic grid it plans the task as the second guess, pinned it does not.)"""
    import uaplan.restarts

    monkeypatch.setattr(uaplan.restarts, "EASIER_AFTER", ())
    pinned = plan(load_task(os.path.join(EXAMPLES, "rr_friction_restarts.yaml")).problem, restarts=4)
    result = plan(task_from_mapping(stripped("rr_friction_restarts.yaml"), base_dir=EXAMPLES).problem, restarts=4)
    assert result.success and result.attempts == pinned.attempts == 2
    assert result.problem.settings.segments == 1 and result.problem.settings.automatic
    assert result.iterations == pinned.iterations


def test_the_next_initial_guess_starts_on_the_pieces_the_last_one_grew_to():
    """restarts.learned on an uneven automatic grid: the pieces carry over (single shooting after
    a hand-over); a coarser or pinned grid teaches nothing."""
    from types import SimpleNamespace

    from uaplan.restarts import learned

    start = SolverSettings()
    grown = SolverSettings(pieces=(10, 10, 20, 40), automatic=True)
    assert grown.steps == 80 and grown.segments == 4
    result = SimpleNamespace(problem=SimpleNamespace(settings=grown), handed_over=True)
    after = learned(start, result)
    assert (after.pieces, after.steps, after.segments, after.automatic) == ((10, 10, 20, 40), 80, 1, True)
    result.handed_over = False
    assert learned(start, result).pieces == (10, 10, 20, 40) and learned(start, result).segments == 4
    assert learned(grown, SimpleNamespace(problem=SimpleNamespace(settings=start), handed_over=False)) == grown
    pinned = SolverSettings(steps=100)
    assert learned(pinned, result) is pinned


def test_refinement_grows_an_automatic_grids_pieces_in_proportion(monkeypatch):
    """A plan that converges on the automatic grid but misses in the dense re-simulation is
    refined on single shooting with every piece grown by the same factor, the order's
    (missed / (REFINE_AIM tolerance))^(1/p): the uneven shape the motion grew stays."""
    import math
    from types import SimpleNamespace

    from uaplan import refinement
    from uaplan.integrators import INTEGRATORS
    from uaplan.result import Status

    problem = load_task(os.path.join(EXAMPLES, "pr_frictionless.yaml")).problem.with_settings(
        integrator=None, steps=None, segments=4, kernel=None, automatic=True, pieces=(10, 10, 20, 40))
    assert problem.settings.steps == 80 and problem.settings.automatic
    missed, planned = 1e-3, []

    class Refined(Exception):
        pass

    class StandIn:
        def __init__(self, problem, callback=None):
            planned.append(problem.settings)
            if len(planned) > 1:
                raise Refined

        def solve(self):
            return SimpleNamespace(status=Status.UNVERIFIED, verification=SimpleNamespace(terminal_error=missed),
                                   error_norms=np.ones(2), step_sizes=np.ones(2), costs=np.zeros((2, 1)),
                                   elapsed=0.0, lam=problem.initial, horizon=problem.horizon)

    monkeypatch.setattr(refinement, "ImbalancedJacobianPlanner", StandIn)
    with pytest.raises(Refined):
        refinement.solve_refining(problem)
    factor = (missed / (refinement.REFINE_AIM * problem.settings.tolerance)) ** (1 / INTEGRATORS["rk8"].order)
    finer = planned[1]
    assert 2.0 < factor < 16.0 and finer.pieces == tuple(math.ceil(factor * n) for n in (10, 10, 20, 40))
    assert (finer.steps, finer.segments, finer.automatic) == (sum(finer.pieces), 1, True)
