"""Obstacles and clearance bounds: distances against closed forms and an independent Pinocchio
GeometryModel, gradients against finite differences for every shape, refusals naming the pair,
and a plan from a colliding lambda0 that keeps its clearance in the dense re-simulation."""

import base64
import os
import pickle
import re

import numpy as np
import pinocchio as pin
import pytest
import yaml

import uaplan
from conftest import EXAMPLES, URDF, pr_robot, rr_robot
from uaplan.cli import main
from uaplan.collision import Scene
from uaplan.constraints import Clearance
from uaplan.errors import ModelError, TaskError
from uaplan.obstacles import Box, Capsule, Cylinder, Halfspace, Mesh, Sphere
from uaplan.task import load_task, task_from_mapping

RR = os.path.join(URDF, "rr.urdf")
PR = os.path.join(URDF, "pr.urdf")
RRR = os.path.join(URDF, "rrr.urdf")
RR_POST = os.path.join(EXAMPLES, "obstacles", "rr_post.yaml")


def fd_check(clearance, x, h=1e-6, tolerance=1e-4):
    """The constraint's Jacobian against central differences of its values, over the positions."""
    dx, du, dtau = clearance.jacobians(x, None)
    assert du.shape == (clearance.size, 0) and dtau is None
    numeric = np.zeros_like(dx)
    for k in range(x.size):
        e = np.zeros(x.size)
        e[k] = h
        numeric[:, k] = (clearance.values(x + e) - clearance.values(x - e)) / (2 * h)
    scale = max(1.0, np.abs(numeric).max())
    assert np.abs(dx - numeric).max() < tolerance * scale, (np.abs(dx - numeric).max(), clearance.labels)
    return dx


# --- distances against closed forms ---------------------------------------------------------
def test_sphere_and_halfspace_distances_match_closed_forms():
    robot = pr_robot()  # the pendulum's bob is a sphere of radius 0.02 at 0.2 along its link
    scene = Scene(robot, PR, [Sphere("ball", 0.05, [0.1, 0.0, -0.3]), Halfspace("floor", [0, 0, 2.0], -0.5)])
    ball = Clearance(scene, ["pendulum_link", "ball"])
    floor = Clearance(scene, ["pendulum_link", "floor"])
    rng = np.random.default_rng(3)
    for _ in range(10):
        x = np.zeros(4)
        x[0], x[2] = rng.uniform(-0.5, 0.5), rng.uniform(-np.pi, np.pi)
        pin.forwardKinematics(robot.model, robot.data, robot.configuration(robot.split(x)[0]))
        joint = robot.model.getJointId("pendulum")
        bob = robot.data.oMi[joint].act(np.array([0.2, 0.0, 0.0]))
        rows = dict(zip(ball.labels, ball.values(x)))
        bob_row = [label for label in ball.labels if label.endswith("_1-ball")][0]
        assert rows[bob_row] == pytest.approx(np.linalg.norm(bob - [0.1, 0.0, -0.3]) - 0.07, abs=1e-9)
        floor_rows = dict(zip(floor.labels, floor.values(x)))
        # the half-space 2 z <= -0.5 is z <= -0.25 (normal and offset normalized together)
        assert floor_rows[bob_row.replace("ball", "floor")] == pytest.approx(bob[2] + 0.25 - 0.02, abs=1e-9)


def test_distances_agree_with_pinocchio_compute_distances():
    """The scene against a GeometryModel built here from the URDF and Pinocchio's own loop."""
    robot = rr_robot()
    obstacles = [Cylinder("post", 0.05, 0.2, [0.05, 0.3, 0.0]), Box("crate", [0.2, 0.1, 0.2], [0.7, -0.3, 0], [0, 0, 0.4])]
    clearance = Clearance(Scene(robot, RR, obstacles), ["all", "all"])
    geometry = pin.buildGeomFromUrdf(robot.model, RR, pin.GeometryType.COLLISION)
    links = {g.name: i for i, g in enumerate(geometry.geometryObjects)}
    ids = {}
    for o in obstacles:
        ids[o.name] = geometry.addGeometryObject(pin.GeometryObject(o.name, 0, 0, pin.SE3(o.rotation, o.position),
                                                                    o.geometry()))
    pairs = []
    for label in clearance.labels:
        link, obstacle = label.split("-")
        pairs.append(geometry.addCollisionPair(pin.CollisionPair(links[f"{link}_0"], ids[obstacle])) or
                     len(geometry.collisionPairs) - 1)
    data = pin.GeometryData(geometry)
    rng = np.random.default_rng(0)
    for _ in range(20):
        x = np.concatenate([rng.uniform(-np.pi, np.pi, 1), [0], rng.uniform(-np.pi, np.pi, 1), [0]])
        pin.computeDistances(robot.model, robot.data, geometry, data, robot.configuration(robot.split(x)[0]))
        expected = [data.distanceResults[k].min_distance for k in range(len(geometry.collisionPairs))]
        np.testing.assert_allclose(clearance.values(x), expected, atol=1e-6)


def test_distances_agree_with_coal_called_pair_by_pair():
    """The scene's one computeDistances call per state against coal.distance per pair, from the
    placements Pinocchio gives, in and out of penetration, with a fresh GJK start each time."""
    import coal

    robot = rr_robot()
    obstacles = [Cylinder("post", 0.05, 0.2, [0.05, 0.3, 0.0]), Box("crate", [0.2, 0.1, 0.2], [0.5, -0.1, 0], [0, 0, 0.4]),
                 Sphere("ball", 0.08, [-0.3, 0.4, 0.0])]
    scene = Scene(robot, RR, obstacles)
    clearance = Clearance(scene, ["all", "all"])
    data, geometry = robot.model.createData(), pin.GeometryData(scene.geometry)
    request = coal.DistanceRequest()
    request.gjk_tolerance, request.epa_tolerance = 1e-10, 1e-8
    rng = np.random.default_rng(5)
    inside = 0
    for _ in range(40):
        x = np.concatenate([rng.uniform(-np.pi, np.pi, 1), [0], rng.uniform(-np.pi, np.pi, 1), [0]])
        pin.updateGeometryPlacements(robot.model, data, scene.geometry, geometry, robot.configuration(robot.split(x)[0]))
        expected = []
        for i, j in clearance.pairs:
            a, b = geometry.oMg[i], geometry.oMg[j]
            expected.append(coal.distance(scene.geometry.geometryObjects[i].geometry,
                                          coal.Transform3s(a.rotation, a.translation),
                                          scene.geometry.geometryObjects[j].geometry,
                                          coal.Transform3s(b.rotation, b.translation), request, coal.DistanceResult()))
        np.testing.assert_allclose(clearance.values(x), expected, rtol=0, atol=1e-9)
        inside += int(np.sum(np.array(expected) < 0))
    assert inside >= 5  # penetrations among them


def test_a_list_of_pairs_changed_between_calls_measures_the_new_pairs():
    """The scene data keeps the model of the pairs it was last asked for; a list the caller then
    changes must not be served that model (a clearance's own tuple may be)."""
    robot = rr_robot()
    scene = Scene(robot, RR, [Cylinder("post", 0.05, 0.2, [0.05, 0.3, 0.0]), Sphere("ball", 0.08, [-0.3, 0.4, 0.0])])
    clearance = Clearance(scene, ["all", "all"])
    data, q = clearance._data, np.array([0.3, -0.4])
    every = data.distances(q, clearance.pairs)
    pairs = list(clearance.pairs)
    assert data.distances(q, pairs).tolist() == every.tolist()
    pairs[:] = pairs[1:2]
    np.testing.assert_array_equal(data.distances(q, pairs), every[1:2])
    assert data.distances(q, clearance.pairs).tolist() == every.tolist()


def test_a_pair_whose_penetration_coal_gives_up_on_is_measured_again(monkeypatch):
    """coal's -DBL_MAX (EPA gave up) for one pair: that pair is measured again at the looser EPA
    tolerance, the others are kept, and the gradient uses the new witness points."""
    import uaplan.collision as collision

    robot = rr_robot()
    clearance = Clearance(Scene(robot, RR, [Cylinder("post", 0.05, 0.2, [0.05, 0.3, 0.0])]), ["all", "post"])
    x = np.array([1.28, 0.0, 0.0, 0.0])  # the upper arm through the post
    d0, J0 = clearance.values_and_jacobians(x)[0], clearance.jacobians(x)[0]
    assert d0.min() < -0.01
    real = pin.computeDistances

    def failing(geometry, data):
        real(geometry, data)
        data.distanceResults[0].min_distance = -np.finfo(float).max

    monkeypatch.setattr(collision.pin, "computeDistances", failing)
    np.testing.assert_allclose(clearance.values(x), d0, atol=1e-5)
    np.testing.assert_allclose(clearance.jacobians(x)[0], J0, atol=1e-4)


# --- gradients against finite differences --------------------------------------------------
SHAPES = [
    Sphere("it", 0.1, [0.35, 0.25, 0.05]),
    Box("it", [0.2, 0.15, 0.3], [0.4, 0.3, 0.0], [0.2, -0.3, 0.5]),
    Capsule("it", 0.05, 0.3, [0.3, 0.35, 0.0], [1.2, 0.3, 0.0]),
    Cylinder("it", 0.06, 0.3, [0.45, 0.2, 0.0], [0.3, 0.2, 0.0]),
    Halfspace("it", [0.3, 1.0, 0.2], 0.25),
]


@pytest.mark.parametrize("obstacle", SHAPES, ids=[o.shape for o in SHAPES])
def test_gradient_matches_finite_differences_for_each_shape(obstacle):
    robot = rr_robot()
    clearance = Clearance(Scene(robot, RR, [obstacle]), ["all", "it"])
    rng = np.random.default_rng(1)
    values = []
    for _ in range(8):
        x = np.array([rng.uniform(-1.5, 1.5), 0.3, rng.uniform(-2.5, 2.5), -0.2])
        fd_check(clearance, x)
        values.extend(clearance.values(x))
    assert min(values) < 0.3  # (the states come near the obstacle)


def test_gradient_in_penetration_matches_finite_differences():
    robot = rr_robot()
    clearance = Clearance(Scene(robot, RR, [Sphere("ball", 0.08, [0.3, 0.02, 0.0]), Box("crate", [0.2, 0.2, 0.2],
                                                                                            [0.8, 0.05, 0.0])]),
                          ["all", "all"])
    x = np.array([0.05, 0.0, 0.1, 0.0])  # (not 0: the end of link1 parallel to a face of the crate)
    assert np.sum(clearance.values(x) < 0) >= 2  # link1 through the ball, link2 through the crate
    fd_check(clearance, x, h=1e-5, tolerance=1e-3)


def test_self_collision_gradient_and_pairs():
    robot = uaplan.Robot.from_urdf(RRR, ["elbow", "wrist"])
    scene = Scene(robot, RRR, [])
    # all against link3 skips link2 (adjacent): only link1
    clearance = Clearance(scene, ["all", "link3"])
    assert clearance.labels == ("link1-link3",)
    x = np.zeros(6)
    x[robot.state_index("elbow", "position")] = 2.6
    x[robot.state_index("wrist", "position")] = 2.2
    fd_check(clearance, x)
    with pytest.raises(ModelError, match="itself"):
        Clearance(scene, ["link3", "link3"])


def test_convex_hull_of_a_urdf_collision_mesh_and_a_mesh_obstacle(tmp_path):
    """ur5's STL collision meshes become convex hulls: their distance and gradient against
    finite differences; a mesh obstacle (a cube written as an STL) as its closed-form box."""
    trimesh = pytest.importorskip("trimesh")
    path = tmp_path / "cube.stl"
    trimesh.creation.box(extents=[0.2, 0.2, 0.2]).export(path)
    robot = uaplan.Robot.from_urdf("example-robot-data:ur5", ["wrist_1_joint"])
    mesh = Mesh("cube", str(path), [1.0, 2.0, 1.0], [0.45, 0.1, 0.3], [0.3, 0.2, 0.1])
    twin = Box("twin", [0.2, 0.4, 0.2], [0.45, 0.1, 0.3], [0.3, 0.2, 0.1])
    scene = Scene(robot, "example-robot-data:ur5", [mesh, twin])
    assert type(scene.geometry.geometryObjects[3].geometry).__name__ == "Convex"  # forearm: a hull
    forearm = Clearance(scene, ["forearm_link", "all"])
    rng = np.random.default_rng(2)
    for _ in range(5):
        x = np.zeros(12)
        x[robot.pos_in_x] = rng.uniform(-2, 2, 6)
        values = forearm.values(x)
        assert values[0] == pytest.approx(values[1], abs=1e-7)  # the hull of the cube is the box
        fd_check(forearm, x)


# --- the task file ---------------------------------------------------------------------------
def rr_post(**changes):
    data = yaml.safe_load(open(RR_POST))
    data["robot"]["urdf"] = RR
    for key, value in changes.items():
        data[key] = value
    return data


def test_task_file_builds_scene_and_labels():
    task = load_task(RR_POST)
    clearance = task.problem.bounds[-1]
    assert clearance.labels == ("link1-post", "link2-post")
    assert [o.name for o in task.scene.obstacles] == ["post"]
    assert task.problem.penalty.compiled_spec() is None  # the Python kernel runs it
    again = pickle.loads(pickle.dumps(clearance))  # (batch workers get their tasks pickled)
    x = np.array([0.3, 0.1, -0.4, 0.2])
    np.testing.assert_array_equal(again.values(x), clearance.values(x))
    assert task.problem.fingerprint() == load_task(RR_POST).problem.fingerprint()
    moved = rr_post(obstacles=[{"name": "post", "shape": "cylinder", "radius": 0.05, "length": 0.2,
                                "position": [0.06, 0.3, 0]}])
    assert task_from_mapping(moved).problem.fingerprint() != task.problem.fingerprint()


#: link1 through the post at (0.05, 0.3): the shoulder at atan2(0.3, 0.05)
THROUGH = float(np.arctan2(0.3, 0.05))


@pytest.mark.parametrize("which, state", [("start", {"shoulder": [THROUGH, 0], "elbow": [0, 0]}),
                                          ("goal", {"shoulder": [THROUGH, 0], "elbow": [0.3, 0]})])
def test_start_or_goal_in_collision_is_refused_naming_the_pair(which, state):
    with pytest.raises(TaskError) as error:
        task_from_mapping(rr_post(**{which: state}))
    assert error.value.key == "bounds[1]"
    assert f"the {which} value link1-post = " in str(error.value)


def test_start_in_collision_exits_2_writing_nothing(tmp_path, capsys):
    data = rr_post(start={"shoulder": [THROUGH, 0], "elbow": [0, 0]})
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    assert main(["solve", str(task), "-o", str(tmp_path / "r.npz"), "--quiet"]) == 2
    assert "link1-post" in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["task.yaml"]


@pytest.mark.parametrize("changes, key, reason", [
    ({"shape": "cone"}, "obstacles[0].shape", "must be one of"),
    ({"radius": -1}, "obstacles[0].radius", "must be in"),
    ({"radius": "nan"}, "obstacles[0].radius", "must be a number"),
    ({"radius": 1e9}, "obstacles[0].radius", "must be in (0, 1000]"),
    ({"name": "link1"}, "obstacles[0].name", "name of a link"),
    ({"name": "all"}, "obstacles[0].name", "not 'all'"),
    ({"position": [0, 0]}, "obstacles[0].position", "three numbers"),
    ({"colour": "red"}, "obstacles[0].colour", "unknown key"),
    ({"length": None}, "obstacles[0].length", "must be a number"),
])
def test_bad_obstacles_are_refused_with_their_key(changes, key, reason):
    data = rr_post()
    data["obstacles"][0].update(changes)
    with pytest.raises(TaskError) as error:
        task_from_mapping(data)
    assert error.value.key == key and reason in str(error.value), str(error.value)


def test_more_obstacle_refusals():
    data = rr_post()
    data["obstacles"].append(dict(data["obstacles"][0]))
    with pytest.raises(TaskError, match="repeats the name"):
        task_from_mapping(data)
    data = rr_post(obstacles=[{"name": "floor", "shape": "halfspace", "normal": [0, 0, 0]}])
    with pytest.raises(TaskError, match="must not be zero"):
        task_from_mapping(data)
    data = rr_post(obstacles=[{"name": "part", "shape": "mesh", "file": "no/such.stl"}])
    with pytest.raises(TaskError, match="does not exist"):
        task_from_mapping(data)
    data = rr_post(obstacles=[{"name": "box", "shape": "box", "position": [0, 0, 1]}])
    with pytest.raises(TaskError) as error:
        task_from_mapping(data)
    assert error.value.key == "obstacles[0].size"


@pytest.mark.parametrize("distance, key, reason", [
    (["link9", "post"], "bounds[1].distance[0]", "no link"),
    (["base", "post"], "bounds[1].distance[0]", "no <collision> geometry"),
    (["link1", "pillar"], "bounds[1].distance[1]", "neither an obstacle"),
    (["post", "link1"], "bounds[1].distance[0]", "is a link"),
    (["link1"], "bounds[1].distance", "two names"),
    ("post", "bounds[1].distance", "two names"),
])
def test_bad_clearance_bounds_are_refused_with_their_key(distance, key, reason):
    data = rr_post()
    data["bounds"][1]["distance"] = distance
    with pytest.raises(TaskError) as error:
        task_from_mapping(data)
    assert error.value.key == key and reason in str(error.value), str(error.value)


# --- planning ------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def planned():
    task = load_task(RR_POST)
    return task, uaplan.plan(task.problem)


def independent_distances(robot, urdf, obstacles, states):
    """The smallest distance of every link to every obstacle at each state, by coal through a
    GeometryModel built here (not the scene of the plan)."""
    geometry = pin.buildGeomFromUrdf(robot.model, urdf, pin.GeometryType.COLLISION)
    links = list(range(len(geometry.geometryObjects)))
    for o in obstacles:
        index = geometry.addGeometryObject(pin.GeometryObject(o.name, 0, 0, pin.SE3(o.rotation, o.position),
                                                              o.geometry()))
        for link in links:
            geometry.addCollisionPair(pin.CollisionPair(link, index))
    data = pin.GeometryData(geometry)
    out = np.empty(len(states))
    for k, x in enumerate(states):
        pin.computeDistances(robot.model, robot.data, geometry, data, robot.configuration(robot.split(x)[0]))
        out[k] = min(r.min_distance for r in data.distanceResults)
    return out


def test_plan_from_a_colliding_lambda0_keeps_its_clearance(planned):
    task, result = planned
    problem = task.problem
    clearance = problem.bounds[-1]
    # lambda0's own motion and the plan without the post both pass through it
    first = problem.end_point_map()(problem.initial)
    assert clearance.values(first.x).min() < 0
    free = uaplan.plan(load_task(os.path.join(EXAMPLES, "rr_frictionless.yaml")).problem)
    assert free.success and clearance.values(free.verification.x[::20]).min() < -0.03
    assert result.success, result.summary()
    v = result.verification
    assert len(v.t) >= 20000
    reports = {b.label: b for b in v.bounds}
    assert reports["link1-post"].held and reports["link2-post"].held
    assert min(reports["link1-post"].minimum, reports["link2-post"].minimum) >= 0.02
    distances = independent_distances(problem.robot, RR, task.scene.obstacles, v.x)
    assert distances.min() >= 0.02
    assert distances.min() == pytest.approx(min(reports["link1-post"].minimum, reports["link2-post"].minimum),
                                            abs=1e-6)
    # and the independent scipy re-simulation of the problem's dynamics reaches the goal
    assert v.terminal_error < 1e-5


def test_figures_and_animation_show_the_obstacles(planned, tmp_path):
    task, result = planned
    paths = uaplan.plot_result(task.problem, result, str(tmp_path), scene=task.scene)
    assert {os.path.basename(p) for p in paths} >= {"bounds.png", "path.png"}
    image = __import__("matplotlib.pyplot", fromlist=["imread"]).imread(str(tmp_path / "path.png"))
    grey = np.all(np.abs(image[..., :3] - image[..., :1]) < 0.02, axis=-1) & (image[..., 0] > 0.6) & \
        (image[..., 0] < 0.85)
    assert grey.sum() > 300  # the post's disc
    html = uaplan.export_html(task.problem, result, task.urdf, str(tmp_path / "motion.html"))
    text = open(html, encoding="utf-8").read()
    commands = [base64.b64decode(c) for c in re.findall(r"base64,([A-Za-z0-9+/=]+)", text)]
    assert any(b"/uaplan/obstacles/post" in c and b"set_object" in c for c in commands)


def test_every_obstacle_example_loads_and_is_listed():
    folder = os.path.join(EXAMPLES, "obstacles")
    listed = open(os.path.join(EXAMPLES, "README.md"), encoding="utf-8").read()
    names = sorted(n for n in os.listdir(folder) if n.endswith((".yaml", ".py")))
    assert "rr_post.yaml" in names and "ur5_table_crate.yaml" in names
    for name in names:
        assert f"`obstacles/{name}`" in listed, name
        if name.endswith(".yaml"):
            task = load_task(os.path.join(folder, name))
            assert task.scene is not None and any(b.kind == "distance" for b in task.problem.bounds)


def test_bounds_that_are_not_a_list_are_refused_beside_obstacles():
    # (the scene is built when an entry names a distance: a bounds section that is no list
    # reached that test first and raised TypeError, found by the fuzzer)
    for value in (True, 3, "distance"):
        with pytest.raises(TaskError) as error:
            task_from_mapping(rr_post(bounds=value))
        assert error.value.key == "bounds"


@pytest.mark.parametrize("obstacle", SHAPES[:4] + [Halfspace("it", [0.0, 0.6, 0.8], -0.1)], ids=lambda o: o.shape)
def test_drawn_triangles_lie_on_the_planned_surface(obstacle):
    """The animation's mesh against the shape's closed form in its frame: every vertex is on the
    surface (a half-space: on its plane or on the underside of the 0.01 m slab drawn for it)."""
    vertices, faces = obstacle.triangles()
    assert faces.max() < len(vertices) and len(faces) >= 12
    spec = obstacle.spec()
    for v in vertices:
        if obstacle.shape == "sphere":
            gap = np.linalg.norm(v) - spec["radius"]
        elif obstacle.shape == "box":
            gap = np.max(np.abs(v) / (0.5 * np.asarray(spec["size"]))) - 1.0
        elif obstacle.shape == "capsule":
            axis = np.array([0.0, 0.0, np.clip(v[2], -0.5 * spec["length"], 0.5 * spec["length"])])
            gap = np.linalg.norm(v - axis) - spec["radius"]
        elif obstacle.shape == "cylinder":
            radial, along = np.linalg.norm(v[:2]) - spec["radius"], abs(v[2]) - 0.5 * spec["length"]
            gap = max(radial, along)  # (0 on the surface, negative inside)
        else:
            height = np.asarray(spec["normal"]) @ v - spec["offset"]
            gap = min(abs(height), abs(height + 0.01))
        assert abs(gap) < 1e-9, (obstacle.shape, v, gap)


def test_penalty_gradient_of_a_clearance_matches_finite_differences():
    """The penalty asks a clearance for its values and Jacobians in one call (one coal distance
    per pair and stage): that call against the two separate ones, and the penalty's gradient
    against finite differences of its value."""
    from uaplan.penalty import Penalty

    robot = rr_robot()
    clearance = Clearance(Scene(robot, RR, [Sphere("ball", 0.08, [0.3, 0.02, 0.0])]), ["all", "ball"], 0.02)
    x = np.array([0.05, 0.3, 0.1, -0.2])
    z, (dx, du, dtau) = clearance.values_and_jacobians(x, np.zeros(1))
    np.testing.assert_array_equal(z, clearance.values(x))
    np.testing.assert_array_equal(dx, clearance.jacobians(x, np.zeros(1))[0])
    penalty = Penalty([clearance], 100.0, 4, 1)
    value, gx, gu = penalty.value_and_gradient(x, np.zeros(1))
    assert value == pytest.approx(penalty.value(x, np.zeros(1)), rel=1e-12) and value > 0.01
    h = 1e-7
    numeric = [(penalty.value(x + h * e, np.zeros(1)) - penalty.value(x - h * e, np.zeros(1))) / (2 * h)
               for e in np.eye(4)]
    np.testing.assert_allclose(gx, numeric, rtol=1e-5, atol=1e-7)
    assert not np.any(gu)
