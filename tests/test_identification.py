"""Identification of the link masses and the joint friction from a run, the run log, and the
identify-and-replan loop."""

import os

import numpy as np
import pytest
import yaml
from conftest import EXAMPLES

import uaplan
from uaplan.closed_loop import Plant
from uaplan.errors import ModelError, ResultFileError, TaskError
from uaplan.export import read_run, write_run
from uaplan.identification import body_regressor, identify


def _task(name):
    return uaplan.load_task(os.path.join(EXAMPLES, name))


def test_the_body_columns_add_up_to_pinocchios_rnea(rng):
    import pinocchio as pin

    robot = _task("rrr_two_passive.yaml").problem.robot
    for _ in range(3):
        q = robot.configuration(rng.normal(size=robot.nv))
        v, a = rng.normal(size=robot.nv), rng.normal(size=robot.nv)
        Y = body_regressor(robot, q, v, a)
        assert Y.shape == (robot.nv, robot.model.njoints - 1)
        np.testing.assert_allclose(Y.sum(axis=1), pin.rnea(robot.model, robot.data, q, v, a), atol=1e-10)


def _run(robot, plant, x0, rate=1000.0, seconds=1.5, seed=0):
    """A run of ``plant`` under random smooth torques held at ``rate`` (the identification's
    data), with a light PD on the active joints so the motion stays bounded."""
    rng = np.random.default_rng(seed)
    ticks = int(seconds * rate)
    t = np.arange(ticks + 1) / rate
    phases = rng.uniform(0, 2 * np.pi, (robot.m, 3))
    x = np.array(x0, float)
    X, taus = [x], []
    for k in range(ticks):
        wave = np.array([sum(np.sin((i + 1) * 3.0 * t[k] + phases[j, i]) for i in range(3)) for j in range(robot.m)])
        q_a, v_a = x[robot.x_qa], x[robot.x_va]
        tau = 2.0 * wave - 4.0 * q_a - 0.5 * v_a
        taus.append(tau)
        x = plant.hold(x, tau, 1.0 / rate, 4)
        X.append(x)
    return t, np.array(X), np.array(taus)


@pytest.mark.parametrize("name", ["rr_friction.yaml", "rrr_two_passive.yaml", "pr_friction.yaml"])
def test_identify_recovers_the_masses_and_friction_of_a_simulated_robot(name):
    """The plant (Pinocchio's ABA on scaled inertias, friction added) driven by held torques:
    the fit (Pinocchio's RNEA regressor on the nominal model) finds its factors."""
    robot = _task(name).problem.robot
    nb = robot.model.njoints - 1
    masses = np.linspace(0.95, 1.05, nb)
    friction = np.linspace(0.9, 1.1, robot.nv)
    plant = Plant(robot, masses, friction)
    t, x, tau = _run(robot, plant, _task(name).problem.start)
    fit = identify(robot, t, x, tau)
    np.testing.assert_allclose(fit.mass_scale, masses, rtol=2e-3)
    np.testing.assert_allclose(fit.friction, robot.damping * friction, atol=2e-3 * max(robot.damping.max(), 0.01))
    assert fit.samples == len(t) - 1 and fit.residual < 1e-2
    assert np.all(fit.mass_scale_error < 1e-2) and "mass scale" in fit.table()
    # the identified robot's inertias are the plant's
    identified = fit.robot(robot)
    for j in range(1, nb + 1):
        assert identified.model.inertias[j].mass == pytest.approx(plant.model.inertias[j].mass, rel=2e-3)
        np.testing.assert_allclose(identified.model.inertias[j].inertia, plant.model.inertias[j].inertia,
                                   rtol=2e-3, atol=1e-12)


def test_identify_on_the_model_itself_finds_the_model():
    robot = _task("rr_friction.yaml").problem.robot
    plant = Plant(robot, np.ones(robot.model.njoints - 1), np.ones(robot.nv))
    fit = identify(robot, *_run(robot, plant, _task("rr_friction.yaml").problem.start, seed=3))
    np.testing.assert_allclose(fit.mass_scale, 1.0, atol=1e-4)
    np.testing.assert_allclose(fit.friction, robot.damping, atol=1e-4)


def test_identify_refuses_runs_of_the_wrong_shape():
    robot = _task("rr_friction.yaml").problem.robot
    t = np.linspace(0, 1, 5)
    with pytest.raises(uaplan.UaplanError, match="log"):
        identify(robot, t, np.zeros((5, 3)), np.zeros((4, 1)))
    with pytest.raises(uaplan.UaplanError, match="increase"):
        identify(robot, t[::-1], np.zeros((5, 4)), np.zeros((4, 1)))
    with pytest.raises(uaplan.UaplanError, match="finite"):
        identify(robot, t, np.full((5, 4), np.nan), np.zeros((4, 1)))


def test_mass_scale_scales_the_bodies_and_is_validated():
    import pinocchio as pin

    model = uaplan.robot.load_model(os.path.join(os.path.dirname(EXAMPLES), "urdf", "rr.urdf"))
    robot = uaplan.Robot(model, ["elbow"], mass_scale={"elbow": 1.5})
    j = model.getJointId("elbow")
    assert robot.model.inertias[j].mass == pytest.approx(1.5 * model.inertias[j].mass)
    np.testing.assert_allclose(robot.model.inertias[j].lever, model.inertias[j].lever)
    np.testing.assert_allclose(robot.model.inertias[j].inertia, 1.5 * model.inertias[j].inertia)
    assert robot.model.inertias[1].mass == model.inertias[1].mass and robot.mass_scale == {"elbow": 1.5}
    assert isinstance(robot.model.inertias[j], pin.Inertia)
    for bad, key in (({"wrist": 1.0}, "mass_scale.wrist"), ({"elbow": 0.0}, "mass_scale.elbow"),
                     ({"elbow": -1.0}, "mass_scale.elbow"), ({"elbow": True}, "mass_scale.elbow"),
                     ({"elbow": float("nan")}, "mass_scale.elbow"), ({"elbow": 1e9}, "mass_scale.elbow"),
                     ([1.0], "mass_scale")):
        with pytest.raises(ModelError) as e:
            uaplan.Robot(model, ["elbow"], mass_scale=bad)
        assert e.value.argument == key


@pytest.mark.parametrize("value, match", [("{wrist: 1.0}", "robot.mass_scale.wrist"),
                                           ("{elbow: 0}", "robot.mass_scale.elbow"),
                                           ("{elbow: abc}", "robot.mass_scale.elbow"),
                                           ("[1.0]", "robot.mass_scale")])
def test_the_task_files_mass_scale_is_validated(tmp_path, value, match):
    text = open(os.path.join(EXAMPLES, "rr_friction.yaml")).read().replace(
        "../urdf/", os.path.join(os.path.dirname(EXAMPLES), "urdf", ""))
    text = text.replace("  passive: [elbow]", f"  passive: [elbow]\n  mass_scale: {value}")
    assert "mass_scale" in text
    path = tmp_path / "t.yaml"
    path.write_text(text)
    with pytest.raises(TaskError, match=match.replace(".", r"\.")):
        uaplan.load_task(str(path))


# ---- the run log -------------------------------------------------------------------------------
def test_a_run_log_reads_back_as_written(tmp_path):
    problem = _task("rrr_two_passive.yaml").problem
    robot = problem.robot
    plant = Plant(robot, np.ones(robot.model.njoints - 1), np.ones(robot.nv))
    t, x, tau = _run(robot, plant, problem.start, rate=200.0, seconds=0.2)
    path = write_run(tmp_path / "run.csv", robot, t, x, tau)
    header = open(path).readline().strip().split(",")
    assert header[0] == "t" and header[1:5] == [f"{robot.joints[0].name}.{k}" for k in ("q", "dq", "ddq", "tau")]
    t2, x2, tau2 = read_run(path, robot)
    np.testing.assert_array_equal(t2, t)
    np.testing.assert_array_equal(x2, x)
    np.testing.assert_array_equal(tau2, tau)
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    passive = [4 * i + 4 for i, j in enumerate(robot.joints) if j.passive]
    assert np.all(table[:, passive] == 0.0)


@pytest.mark.parametrize("change, match", [
    (lambda lines: [lines[0].replace("elbow.dq", "elbow.v")] + lines[1:], "elbow.v"),
    (lambda lines: [lines[0].replace(",elbow.tau", ",shoulder.tau")] + lines[1:], "twice"),
    (lambda lines: lines[:3], "lines"),
    (lambda lines: lines[:2] + [lines[1]] + lines[2:], "increase"),
    (lambda lines: lines[:2] + ["nan" + lines[2][lines[2].index(","):]] + lines[3:], "finite"),
    (lambda lines: lines[:2] + [lines[2] + ",1"] + lines[3:], "values"),
    (lambda lines: lines[:2] + [lines[2].replace(",", ",x", 1)] + lines[3:], "not a number"),
])
def test_a_bad_run_log_is_refused_with_what_is_wrong(tmp_path, change, match):
    problem = _task("rr_friction.yaml").problem
    robot = problem.robot
    plant = Plant(robot, np.ones(2), np.ones(2))
    path = write_run(tmp_path / "run.csv", robot, *_run(robot, plant, problem.start, rate=100.0, seconds=0.1))
    lines = open(path).read().splitlines()
    (tmp_path / "bad.csv").write_text("\n".join(change(lines)) + "\n")
    with pytest.raises(ResultFileError, match=match):
        read_run(tmp_path / "bad.csv", robot)


# ---- identify and replan -----------------------------------------------------------------------
def test_a_second_run_after_identification_tracks_far_better():
    """pr_friction under model error: the closed loop of the identified and replanned robot
    ends much closer to the goal than its first closed-loop run."""
    from uaplan.closed_loop import simulate_closed_loop
    from uaplan.tracking import tracking_gains

    problem = _task("pr_friction.yaml").problem
    result = uaplan.plan(problem)
    gains = tracking_gains(problem, result)
    trials = simulate_closed_loop(problem, result, gains, trials=1, open_loop=False, identify=True, seed=2)
    first, second = trials.closed_loop[0], trials.identified[0]
    assert second.terminal_error < 0.1 * first.terminal_error and second.terminal_error < 5e-3
    assert "identified" in trials.table()


def test_uaplan_identify_writes_the_task_of_the_identified_robot(tmp_path, capsys):
    import uaplan.cli

    text = open(os.path.join(EXAMPLES, "pr_friction.yaml")).read().replace(
        "../urdf/", os.path.join(os.path.dirname(EXAMPLES), "urdf", ""))
    task = tmp_path / "pr.yaml"
    task.write_text(text)
    result, log, out = tmp_path / "plan.npz", tmp_path / "run.csv", tmp_path / "sub" / "identified.yaml"
    out.parent.mkdir()
    assert uaplan.cli.main(["solve", str(task), "-o", str(result), "--quiet"]) == 0
    argv = ["track", str(task), str(result), "--trials", "1", "--log", str(log), "--identify", "--plot",
            str(tmp_path / "figures")]
    assert uaplan.cli.main(argv) == 0
    printed = capsys.readouterr().out
    assert "identified " in printed and "run log written" in printed
    assert (tmp_path / "figures" / "tracking.png").stat().st_size > 0
    # the output may not replace an input, and nothing is written then
    assert uaplan.cli.main(["identify", str(task), str(log), "-o", str(log)]) == 2
    assert "--output" in capsys.readouterr().err
    assert uaplan.cli.main(["identify", str(task), str(log), "--result", str(result), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "mass scale" in printed and "task written" in printed
    written = yaml.safe_load(out.read_text())
    fit = identify(uaplan.load_task(str(task)).problem.robot,
                   *read_run(log, uaplan.load_task(str(task)).problem.robot))
    assert written["robot"]["mass_scale"]["pendulum"] == pytest.approx(fit.mass_scale[1], rel=1e-5)
    assert written["robot"]["friction"]["pendulum"] == pytest.approx(fit.friction[1], rel=1e-5)
    np.testing.assert_allclose(written["control"]["initial"], np.load(result)["lambda"], rtol=1e-15)
    # the new task loads from its own folder (the URDF path rebased) and plans in a few iterations
    again = uaplan.load_task(str(out))
    assert again.problem.fingerprint() != uaplan.load_task(str(task)).problem.fingerprint()
    replanned = uaplan.plan(again.problem)
    assert replanned.success and replanned.iterations < 15


def test_a_parameter_the_run_does_not_excite_keeps_the_models_value():
    """A run that never moves: no velocity, so no friction is seen; it stays the model's with an
    infinite error, and the fit of the rest is not singular."""
    robot = _task("rr_friction.yaml").problem.robot
    t = np.linspace(0.0, 0.1, 11)
    x = np.zeros((11, robot.state_dim))
    fit = identify(robot, t, x, np.zeros((10, robot.m)))
    np.testing.assert_array_equal(fit.friction, robot.damping)
    assert np.all(np.isinf(fit.friction_error)) and np.all(np.isfinite(fit.mass_scale))
