"""Obstacle growth (uaplan/obstacle_growth.py, solver.grow_obstacles): shrunk obstacles inside
their full-size selves, the stage problems, and the three-link arm reaching between two boxes,
which plans through the stages and keeps its clearance in the dense re-simulation (checked with
coal through a GeometryModel built here), where the plan without the boxes collides."""

import copy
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
from uaplan.obstacle_growth import CONVERGED_ON_GRID, growing, stage_label, stage_problem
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
    from uaplan.cli import Progress
    from uaplan.iteration import Iteration

    class Stream:
        text = ""

        def write(self, text):
            self.text += text

        def flush(self):
            pass

    stream = Stream()
    progress = Progress(stream, stages=4)
    for stage in (0, 0, 1, 1, 2):
        progress(Iteration(1, 1.0, 1.0, 0.0, 1.0, 1, 0.1, stage=stage))
    notes = [line for line in stream.text.splitlines() if line.startswith("obstacle growth")]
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
