"""Obstacle growth (uaplan/obstacle_growth.py, solver.grow_obstacles): shrunk obstacles inside
their full-size selves, the stage problems, and the three-link arm reaching between two boxes,
which plans through the stages and keeps its clearance in the dense re-simulation (checked with
coal through a GeometryModel built here), where the plan without the boxes collides."""

import copy
import io
import os

import coal
import numpy as np
import pinocchio as pin
import pytest
import yaml

import uaplan
from conftest import EXAMPLES, URDF, rr_robot
from uaplan.cli import main
from uaplan.collision import Scene
from uaplan.constraints import Clearance
from uaplan.errors import ModelError, TaskError
from uaplan.discretization import unpinned
from uaplan.obstacle_growth import (CONVERGED_ON_GRID, DROPPED, WAYS, growing, side_by_side, stage_label,
                                     stage_problem)
from uaplan.obstacles import Box, Capsule, Cylinder, Halfspace, Mesh, Sphere
from uaplan.result import Status
from uaplan.task import load_task, read_yaml, task_from_mapping

RR = os.path.join(URDF, "rr.urdf")
GAP = os.path.join(EXAMPLES, "obstacles", "rrr_gap.yaml")


def cube_stl(path, offset):
    """A unit cube's STL, its corner at ``offset`` from the file's origin (outside the cube)."""
    import trimesh

    cube = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    cube.apply_translation(np.asarray(offset, float) + 0.5)
    cube.export(path)
    return path


def shapes(tmp_path):
    return [Sphere("it", 0.1, [0.35, 0.25, 0.05]),
            Box("it", [0.2, 0.15, 0.3], [0.4, 0.3, 0.0], [0.2, -0.3, 0.5]),
            Capsule("it", 0.05, 0.3, [0.3, 0.35, 0.0], [1.2, 0.3, 0.0]),
            Cylinder("it", 0.06, 0.3, [0.45, 0.2, 0.0], [0.3, 0.2, 0.0]),
            Mesh("it", cube_stl(str(tmp_path / "cube.stl"), [2.0, 0.0, 0.0]), [0.2, 0.1, 0.3], [0.1, 0.2, 0.0],
                 [0.0, 0.3, 0.2])]


def signed_distance_to(solid, point):
    """coal's signed distance from a point (a tiny sphere) to an obstacle."""
    request, result = coal.DistanceRequest(), coal.DistanceResult()
    request.gjk_tolerance = 1e-10
    here = coal.Transform3s(np.eye(3), np.asarray(point, float))
    there = coal.Transform3s(solid.rotation, np.asarray(solid.position, float))
    return coal.distance(coal.Sphere(1e-9), here, solid.geometry(), there, request, result)


@pytest.mark.parametrize("index", range(5), ids=["sphere", "box", "capsule", "cylinder", "mesh"])
def test_a_shrunk_obstacle_lies_inside_the_grown_one(tmp_path, index):
    """Every point of the obstacle at a smaller scale is inside it at a larger one (coal's signed
    distance to it is negative), and the scale changes the size as it says."""
    solid = shapes(tmp_path)[index]
    previous = None
    for factor in (0.25, 0.5, 0.75, 1.0):
        grown = solid.scaled(factor)
        assert type(grown) is type(solid) and grown.name == solid.name
        if previous is not None:
            for point in previous.outline():
                assert signed_distance_to(grown, point) < 1e-9, (factor, point)
        previous = grown
    assert solid.scaled(1.0) == solid
    half = solid.scaled(0.5)
    if isinstance(solid, Box):
        np.testing.assert_allclose(half.size, 0.5 * solid.size)
    elif isinstance(solid, Mesh):  # about the hull's centre, which the file's origin is far from
        np.testing.assert_allclose(half.outline().mean(axis=0), solid.outline().mean(axis=0), atol=1e-12)
        np.testing.assert_allclose(np.ptp(half.outline(), axis=0), 0.5 * np.ptp(solid.outline(), axis=0), atol=1e-12)
    else:
        assert half.radius == 0.5 * solid.radius


def test_a_halfspace_is_itself_at_every_scale_and_factors_are_checked():
    floor = Halfspace("floor", [0, 0, 2.0], -0.5)
    assert floor.scaled(0.25) is floor
    for bad in (0, -0.5, 1.5, float("nan"), "half", True):
        with pytest.raises(ModelError, match="factor"):
            Sphere("ball", 0.1).scaled(bad)
        with pytest.raises(ModelError, match="factor"):
            floor.scaled(bad)


def test_stage_problems_drop_then_grow_the_obstacles():
    task = load_task(GAP)
    problem = task.problem
    assert problem.settings.grow_obstacles == 4 and growing(problem)
    first = stage_problem(problem, 0)
    assert not any(isinstance(b, Clearance) for b in first.bounds)
    for k in (1, 2, 3):
        stage = stage_problem(problem, k)
        (clearance,) = [b for b in stage.bounds if isinstance(b, Clearance)]
        assert clearance.labels == problem.bounds[0].labels and clearance.lower == problem.bounds[0].lower
        for grown, full in zip(clearance.scene.obstacles, problem.bounds[0].scene.obstacles):
            np.testing.assert_allclose(grown.size, k / 4 * full.size)
            np.testing.assert_array_equal(grown.position, full.position)
    assert stage_problem(problem, 4) is problem
    assert [stage_label(k, 4) for k in (0, 2, 4)] == [
        "without the obstacles", "around the obstacles at 2/4 size", "around the obstacles at full size"]
    # no obstacles to grow: solved at once
    data = read_yaml(os.path.join(EXAMPLES, "rr_friction.yaml"))
    data.setdefault("solver", {})["grow_obstacles"] = 3
    assert not growing(task_from_mapping(data, EXAMPLES).problem)


def test_stages_before_the_last_have_no_objective():
    data = read_yaml(os.path.join(EXAMPLES, "obstacles", "rr_post.yaml"))
    data["objective"] = {"control_effort": 1.0}
    data["solver"]["grow_obstacles"] = 2
    problem = task_from_mapping(data, os.path.join(EXAMPLES, "obstacles")).problem
    assert stage_problem(problem, 0).objective is None and stage_problem(problem, 1).objective is None
    assert stage_problem(problem, 2).objective is problem.objective


@pytest.mark.parametrize("value", [-1, 21, 2.5, "four", True, [4], None])
def test_bad_grow_obstacles_is_refused_with_exit_2_writing_nothing(tmp_path, capsys, value):
    data = read_yaml(GAP)
    data["robot"]["urdf"] = os.path.join(URDF, "rrr.urdf")
    data["solver"]["grow_obstacles"] = value
    path = tmp_path / "task.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(TaskError) as error:
        load_task(str(path))
    assert error.value.key == "solver.grow_obstacles", str(error.value)
    assert main(["solve", str(path), "-o", str(tmp_path / "r.npz"), "--quiet"]) == 2
    assert "solver.grow_obstacles" in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["task.yaml"]


# --- the three-link arm between two boxes ----------------------------------------------------------
def independent_least_distance(robot, urdf, obstacles, states):
    """The least distance of every link to every obstacle over the states, by coal called here
    pair by pair on a GeometryModel read from the URDF here (not the plan's scene)."""
    geometry = pin.buildGeomFromUrdf(robot.model, urdf, pin.GeometryType.COLLISION)
    data, gdata = robot.model.createData(), pin.GeometryData(geometry)
    request = coal.DistanceRequest()
    request.gjk_tolerance = 1e-10
    shapes_ = [(o.geometry(), coal.Transform3s(o.rotation, np.asarray(o.position, float))) for o in obstacles]
    least = np.inf
    for x in states:
        pin.updateGeometryPlacements(robot.model, data, geometry, gdata, robot.configuration(robot.split(x)[0]))
        for g, placement in zip(geometry.geometryObjects, gdata.oMg):
            here = coal.Transform3s(placement.rotation, placement.translation)
            for shape, there in shapes_:
                least = min(least, coal.distance(g.geometry, here, shape, there, request, coal.DistanceResult()))
    return least


def progress_lines(reports, stages):
    """What ``uaplan solve``'s progress prints for ``reports`` when piped."""
    from uaplan.cli import Progress

    stream = io.StringIO()
    progress = Progress(stream, stages=stages)
    for it in reports:
        progress(it)
    return stream.getvalue().splitlines()


@pytest.fixture(scope="module")
def gap_plan():
    task = load_task(GAP)
    stages = []
    result = uaplan.plan(task.problem, callback=lambda it: stages.append((it.stage, it.iteration)))
    return task, result, stages


def test_the_arm_reaches_between_the_boxes_through_the_stages(gap_plan):
    task, result, reports = gap_plan
    problem = task.problem
    assert result.success, result.summary()
    v = result.verification
    assert len(v.t) >= 20_000 and v.terminal_error <= problem.settings.tolerance
    clearance = problem.bounds[0]
    obstacles = clearance.scene.obstacles
    least = independent_least_distance(problem.robot, task.urdf, obstacles, v.x)
    assert least >= clearance.lower
    reported = min(b.minimum for b in v.bounds)
    assert reported == pytest.approx(least, abs=1e-7)
    # the stages: each converged on its grid, reported in order, iterations numbered on
    assert [s[0] for s in result.stages] == [stage_label(k, 4) for k in range(4)]
    assert all(stage.status == CONVERGED_ON_GRID for stage in result.stages)
    assert result.all_iterations == result.iterations + sum(stage.iterations for stage in result.stages)
    assert [k for k, _ in reports] == sorted(k for k, _ in reports) and {k for k, _ in reports} == set(range(5))
    assert [i for _, i in reports] == sorted(i for _, i in reports) and reports[-1][1] == result.all_iterations
    assert result.problem.fingerprint() == problem.fingerprint()  # the task itself, not a stage
    # the plan without the boxes sweeps the hand through one of them
    free = uaplan.plan(stage_problem(problem, 0))
    assert free.success
    assert independent_least_distance(problem.robot, task.urdf, obstacles, free.verification.x[::10]) < -0.05


def test_without_growth_the_arm_stalls_in_a_box():
    """The reason for the stages: from lambda0 at full size the hand cuts into a box's corner and
    the iteration stalls there, short of the goal."""
    data = read_yaml(GAP)
    data["solver"].pop("grow_obstacles")
    data["solver"]["max_iterations"] = 40
    problem = task_from_mapping(data, os.path.dirname(GAP)).problem
    result = uaplan.plan(problem)
    assert not result.success and result.status in (Status.STALLED, Status.MAX_ITERATIONS)
    assert result.verification.terminal_error > 0.1


def test_the_summary_the_progress_and_the_result_file_name_the_stages(gap_plan, tmp_path):
    _, result, _ = gap_plan
    summary = result.summary()
    assert "obstacles grown in 4 stages before this plan: without the obstacles converged on its grid in" in summary
    assert f"{result.all_iterations} in all" in summary
    path = tmp_path / "r.npz"
    result.save(str(path))
    with np.load(path) as saved:
        assert list(saved["stage_labels"]) == [s.label for s in result.stages]
        assert list(saved["stage_iterations"]) == [s.iterations for s in result.stages]
        assert int(saved["total_iterations"]) == result.all_iterations
    loaded = uaplan.load_result(str(path))
    assert [(s.label, s.status, s.iterations) for s in loaded.stages] == \
        [(s.label, s.status, s.iterations) for s in result.stages]
    for a, b in zip(loaded.stages, result.stages):
        np.testing.assert_array_equal(a.error_norms, b.error_norms)
        assert a.error_norms.size == b.iterations + 1 and b.error_norms[-1] <= 1e-6
    # the convergence figure draws every stage before the plan: one line each, then the plan's
    import matplotlib

    matplotlib.use("Agg")
    from uaplan.plots import plot_convergence

    captured = {}
    import matplotlib.pyplot as plt

    real_close = plt.close
    plt.close = lambda fig=None: captured.setdefault("fig", fig)
    try:
        plot_convergence(load_task(GAP).problem, loaded, str(tmp_path))
    finally:
        plt.close = real_close
    lines = [line for line in captured["fig"].axes[0].get_lines() if line.get_marker() == "."]
    assert len(lines) == 5 and lines[-1].get_xdata()[0] == sum(s.error_norms.size - 1 for s in result.stages)
    np.testing.assert_array_equal(lines[-1].get_ydata(), result.error_norms)
    from uaplan.iteration import Iteration

    lines = progress_lines([Iteration(1, 1.0, 1.0, 0.0, 1.0, 1, 0.1, stage=stage) for stage in (0, 0, 1, 1, 2)], 4)
    notes = [line for line in lines if line.startswith("obstacle growth")]
    assert notes == ["obstacle growth: stage 1 of 4, around the obstacles at 1/4 size",
                     "obstacle growth: stage 2 of 4, around the obstacles at 2/4 size"]


def test_a_callback_that_stops_a_stage_gets_the_task_s_own_stopped_result():
    task = load_task(GAP)
    result = uaplan.plan(task.problem, callback=lambda it: it.stage == 1 and it.iteration >= 8)
    assert result.status is Status.STOPPED
    assert result.problem.fingerprint() == task.problem.fingerprint()
    assert [b.label for b in result.verification.bounds] == list(task.problem.bounds[0].labels)
    assert [s[1] for s in result.stages] == [CONVERGED_ON_GRID, "stopped"]


def test_an_obstacle_scene_pickles_through_its_grown_stages():
    import pickle

    robot = rr_robot()
    clearance = Clearance(Scene(robot, RR, [Box("crate", [0.2, 0.1, 0.2], [0.5, -0.1, 0])]), ["all", "crate"])
    grown = clearance.scaled(0.5)
    again = pickle.loads(pickle.dumps(grown))
    x = np.array([0.3, 0.0, -0.4, 0.0])
    np.testing.assert_allclose(again.values(x), grown.values(x), atol=1e-12)
    assert np.all(grown.values(x) > clearance.values(x))  # a smaller crate is farther away
    assert copy.copy(grown).labels == clearance.labels


def test_check_names_the_stages_or_says_there_is_nothing_to_grow(tmp_path, capsys):
    assert main(["check", GAP]) == 0
    assert "obstacle growth: 4 stages, from the plan without the obstacles" in capsys.readouterr().out
    data = read_yaml(os.path.join(EXAMPLES, "rr_friction.yaml"))
    data["robot"]["urdf"] = os.path.join(URDF, "rr.urdf")
    data.setdefault("solver", {})["grow_obstacles"] = 3
    path = tmp_path / "task.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["check", str(path)]) == 0
    assert "obstacle growth: 3 stages asked for, but no clearance bound has obstacles to grow" in capsys.readouterr().out


POST = os.path.join(EXAMPLES, "obstacles", "rr_post.yaml")


@pytest.fixture(scope="module")
def post_automatic():
    """The arm past a post on uaplan's own settings: its stages start with two plans side by side."""
    problem = task_from_mapping(unpinned(read_yaml(POST)), os.path.dirname(POST)).problem
    reports = []
    before = np.geterr()
    result = uaplan.plan(problem, callback=reports.append)
    assert np.geterr() == before  # the runs side by side leave numpy's error state as they found it
    return problem, result, reports


def alone(problem, settings, start=None, **changes):
    """A stage's plan by the planner alone (solve(), one run from start to end), not side by side."""
    from dataclasses import replace

    from uaplan.planner import ImbalancedJacobianPlanner

    trial = replace(problem, settings=settings.replace(**changes) if changes else settings)
    if start is not None:
        trial = trial.starting_from(start.lam, start.horizon)
    return ImbalancedJacobianPlanner(trial, resimulate=False).solve()


def test_two_plans_start_the_stages_side_by_side_and_the_first_to_converge_goes_on(post_automatic):
    problem, result, _ = post_automatic
    settings = problem.settings
    assert side_by_side(settings) and settings.obstacle_stages == 3
    assert result.success, result.summary()
    assert [s.label for s in result.stages] == [
        f"{stage_label(0, 3)} {WAYS[0]}", f"{stage_label(0, 3)} {WAYS[1]}",
        f"{stage_label(1, 3)}, from the plan {WAYS[0]}", f"{stage_label(1, 3)}, from the plan {WAYS[1]}",
        stage_label(2, 3)]
    first, second, *pair, last = result.stages
    assert first.status == second.status == last.status == CONVERGED_ON_GRID
    assert sorted(s.status for s in pair) == [CONVERGED_ON_GRID, DROPPED]
    # each of the pair is the run it would be alone, from the plan it started from: stage 0 by
    # multiple and by single shooting from lambda0, then stage 1 from each of their plans
    zero = [alone(stage_problem(problem, 0), settings),
            alone(stage_problem(problem, 0), settings, segments=1, automatic=True)]
    for report, plan in zip((first, second), zero):
        assert plan.status is Status.UNVERIFIED
        np.testing.assert_array_equal(report.error_norms, plan.error_norms)
    assert not np.array_equal(zero[0].lam, zero[1].lam)
    winner = next(k for k, s in enumerate(pair) if s.status == CONVERGED_ON_GRID)
    loser = 1 - winner

    def stage_one(k, **changes):
        return alone(stage_problem(problem, 1), zero[k].problem.settings.replace(segments=1, automatic=True),
                     zero[k], **changes)

    won = stage_one(winner)
    assert won.status is Status.UNVERIFIED
    np.testing.assert_array_equal(pair[winner].error_norms, won.error_norms)
    # the other, alone, has not converged in as many steps, and took the same ones until dropped
    lost = stage_one(loser, max_iterations=won.iterations)
    assert lost.status is Status.MAX_ITERATIONS
    dropped = pair[loser]
    assert dropped.iterations == won.iterations - (loser == 1)  # (branch 1 steps first each turn)
    np.testing.assert_array_equal(dropped.error_norms, lost.error_norms[:dropped.iterations + 1])
    # the stage after them starts from the winner's plan
    after = alone(stage_problem(problem, 2), won.problem.settings.replace(segments=1, automatic=True), won)
    np.testing.assert_array_equal(last.error_norms, after.error_norms)
    assert result.all_iterations == result.iterations + sum(s.iterations for s in result.stages)


def test_the_reports_of_two_plans_side_by_side_count_the_steps_of_both(post_automatic):
    _, result, reports = post_automatic
    numbers = [it.iteration for it in reports]
    assert numbers == sorted(numbers) and numbers[-1] == result.all_iterations
    first, second, *pair, _ = result.stages
    by_stage = {k: [it.branch for it in reports if it.stage == k] for k in range(4)}
    # stage 0: plan 1's reports, then plan 2's; stage 1: the two in turn; then one plan
    assert by_stage[0] == [1] * (first.iterations + 1) + [2] * (second.iterations + 1)
    assert sorted(set(by_stage[1])) == [1, 2] and by_stage[1][:2] == [1, 2]
    assert len(by_stage[1]) == sum(s.iterations + 1 for s in pair)
    assert set(by_stage[2]) == set(by_stage[3]) == {0}
    taken = [it.iteration for it in reports if it.stage == 1 and it.step > 0]
    assert taken == list(range(taken[0], taken[0] + len(taken)))  # one number per step, of either plan
    lines = progress_lines(reports, 3)
    notes = [line for line in lines if line.startswith("obstacle growth")]
    assert notes[:3] == [
        "obstacle growth: plan 1 without the obstacles, by multiple shooting (stage 1 starts from each plan, "
        "step for step: the first to converge goes on)",
        "obstacle growth: plan 2 without the obstacles, by single shooting",
        "obstacle growth: stage 1 of 3, around the obstacles at 1/3 size, from plans 1 and 2 in turn"]
    assert sum(line.startswith("plan 1  iter") for line in lines) == first.iterations + 1 + pair[0].iterations + 1
    assert sum(line.startswith("plan 2  iter") for line in lines) == second.iterations + 1 + pair[1].iterations + 1
    summary = result.summary()
    assert "obstacles grown in 3 stages before this plan: " in summary
    assert f"{pair[1].label if pair[1].status == DROPPED else pair[0].label} dropped after" in summary


def test_a_result_file_keeps_the_plan_dropped_beside_the_other(post_automatic, tmp_path):
    _, result, _ = post_automatic
    path = tmp_path / "r.npz"
    result.save(str(path))
    loaded = uaplan.load_result(str(path))
    assert [(s.label, s.status, s.iterations) for s in loaded.stages] == \
        [(s.label, s.status, s.iterations) for s in result.stages]
    for a, b in zip(loaded.stages, result.stages):
        np.testing.assert_array_equal(a.error_norms, b.error_norms)


@pytest.mark.parametrize("stage", [0, 1])
def test_a_callback_that_stops_the_plans_side_by_side_gets_the_task_s_own_stopped_result(stage):
    """Stopped by the second plan's first step: without the obstacles, or around them at 1/3 size."""
    problem = task_from_mapping(unpinned(read_yaml(POST)), os.path.dirname(POST)).problem
    result = uaplan.plan(problem, callback=lambda it: it.stage == stage and it.branch == 2 and it.step > 0)
    assert result.status is Status.STOPPED
    assert result.problem.fingerprint() == problem.fingerprint()
    clearance = next(b for b in problem.bounds if isinstance(b, Clearance))
    labels = [b.label for b in result.verification.bounds]
    assert labels[-len(clearance.labels):] == list(clearance.labels)  # measured against the post at full size
    statuses = [s.status for s in result.stages]
    if stage == 0:
        assert statuses == [CONVERGED_ON_GRID, "stopped"] and result.stages[1].iterations == 1
    else:
        assert statuses[:2] == [CONVERGED_ON_GRID, CONVERGED_ON_GRID] and "stopped" in statuses[2:]


def test_a_task_that_names_its_discretization_plans_one_plan(tmp_path, capsys):
    """Side by side is uaplan's own choice: a task that names segments gets the one plan it names."""
    pinned = task_from_mapping(read_yaml(GAP) | {"solver": {"grow_obstacles": 4, "segments": 4}},
                               os.path.dirname(GAP)).problem
    assert not pinned.settings.automatic and not side_by_side(pinned.settings)
    data = unpinned(read_yaml(POST))
    data["robot"]["urdf"] = os.path.join(URDF, "rr.urdf")
    path = tmp_path / "post.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["check", str(path)]) == 0
    assert ("two plans without them, by multiple and by single shooting, start stage 1 side by side, and the first "
            "there to converge goes on") in capsys.readouterr().out
    assert main(["check", GAP]) == 0
    assert "side by side" not in capsys.readouterr().out


def test_where_one_plan_without_the_obstacles_fails_the_stages_go_on_from_the_other():
    """The arm past a post with 8 iterations a stage: its plan without the post converges by
    multiple shooting (8 iterations) but not by single shooting (9 needed), so stage 1 starts
    from the one plan, alone."""
    data = unpinned(read_yaml(POST))
    data["solver"]["max_iterations"] = 8
    problem = task_from_mapping(data, os.path.dirname(POST)).problem
    result = uaplan.plan(problem)
    labels = [s.label for s in result.stages]
    assert labels == [f"{stage_label(0, 3)} {WAYS[0]}", f"{stage_label(0, 3)} {WAYS[1]}", stage_label(1, 3),
                      stage_label(2, 3)]
    assert [s.status for s in result.stages[:2]] == [CONVERGED_ON_GRID, Status.MAX_ITERATIONS.value]
    plan = alone(stage_problem(problem, 0), problem.settings)
    start = alone(stage_problem(problem, 1), plan.problem.settings.replace(segments=1, automatic=True), plan)
    np.testing.assert_array_equal(result.stages[2].error_norms, start.error_norms)
    assert result.success, result.summary()
