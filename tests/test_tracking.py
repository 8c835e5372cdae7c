"""Feedback gains along a plan: the discrete Riccati recursion, the zero-order hold, the gains'
layout."""

import os

import numpy as np
import pytest
from conftest import EXAMPLES

import uaplan
from uaplan.errors import ProblemError
from uaplan.tracking import Gains, TrackingWeights, riccati, tracking_gains, zero_order_hold


def test_the_zero_order_hold_of_a_double_integrator_is_its_closed_form():
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    Phi, Gamma = zero_order_hold(A, B, 0.01)
    np.testing.assert_allclose(Phi, [[1.0, 0.01], [0.0, 1.0]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(Gamma, [[0.5e-4], [0.01]], rtol=1e-13)


def test_the_riccati_recursion_on_a_long_horizon_reaches_the_discrete_are():
    """An unstable LTI system (the linearized upright pendulum with a cart): far from the end,
    the recursion's P and gain are those of scipy's solve_discrete_are."""
    from scipy.linalg import solve_discrete_are

    A = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 49.05, 0.0]])
    B = np.array([[0.0], [1.0], [0.0], [-5.0]])
    Phi, Gamma = zero_order_hold(A, B, 0.001)
    Q, R = np.diag([10.0, 1.0, 10.0, 1.0]), np.array([[0.01]])
    N = 6000
    K, P0 = riccati(np.repeat(Phi[None], N, 0), np.repeat(Gamma[None], N, 0), Q, R, 1000.0 * np.eye(4))
    P = solve_discrete_are(Phi, Gamma, Q, R)
    K_are = np.linalg.solve(R + Gamma.T @ P @ Gamma, Gamma.T @ P @ Phi)
    np.testing.assert_allclose(P0, P, rtol=1e-8)
    np.testing.assert_allclose(K[0], K_are, rtol=1e-8)
    # and the gain stabilizes it: the closed loop's spectral radius is below 1, the open loop's not
    assert max(abs(np.linalg.eigvals(Phi))) > 1.0
    assert max(abs(np.linalg.eigvals(Phi - Gamma @ K[0]))) < 1.0
    x = np.array([0.0, 0.0, 0.1, 0.0])
    for k in range(N):
        x = Phi @ x - Gamma @ (K[k] @ x)
    assert np.linalg.norm(x) < 1e-6


def _plan(name):
    task = uaplan.load_task(os.path.join(EXAMPLES, name))
    return task.problem, uaplan.plan(task.problem)


def test_gains_along_a_plan_have_the_documented_layout(tmp_path):
    problem, result = _plan("rr_friction.yaml")
    gains = tracking_gains(problem, result, rate=500.0)
    T, n, m = result.horizon, problem.robot.state_dim, problem.robot.m
    N = int(round(T * 500)) + 1
    assert gains.t.shape == (N,) and gains.t[0] == 0.0 and gains.t[-1] == T
    assert gains.K.shape == (N, m, n) and gains.x.shape == (N, n) and gains.u.shape == (N, m)
    assert gains.tau.shape == (N, m) and gains.input == "torque"
    np.testing.assert_allclose(gains.x[0], problem.start, atol=1e-12)
    np.testing.assert_allclose(gains.x[-1], problem.goal, atol=1e-5)
    # u and tau of tick k: the plan's averaged over the tick (against a 64-point Gauss average)
    nodes, weights = np.polynomial.legendre.leggauss(64)
    k = 5
    inner = gains.t[k] + 0.5 * (nodes + 1.0) * (gains.t[k + 1] - gains.t[k])
    u_inner = problem.basis.controls(result.lam, inner, m)
    np.testing.assert_allclose(gains.u[k], 0.5 * weights @ u_inner, rtol=1e-9)
    np.testing.assert_allclose(gains.u[-1], problem.basis.controls(result.lam, [T], m)[0], atol=1e-12)
    np.testing.assert_allclose(gains.tau[-1], problem.system.torque(gains.x[-1], gains.u[-1]), atol=1e-9)
    # the law: at the reference it returns the reference input, and K is minus the LQR gain
    np.testing.assert_allclose(gains.control(gains.t[7], gains.x[7]), gains.tau[7], atol=1e-12)
    on_u = tracking_gains(problem, result, rate=500.0, input="acceleration")
    np.testing.assert_allclose(on_u.control(gains.t[7], gains.x[7]), on_u.u[7], atol=1e-12)
    path = gains.save(tmp_path / "gains.npz")
    with np.load(path) as saved:
        assert sorted(saved.files) == ["K", "input", "t", "tau", "u", "x"]
        np.testing.assert_array_equal(saved["K"], gains.K)
        assert str(saved["input"]) == "torque"


def test_tracking_weights_are_validated():
    with pytest.raises(ProblemError, match="tracking.control"):
        TrackingWeights(control=0.0).matrices(4, 1)
    with pytest.raises(ProblemError, match="tracking.state"):
        TrackingWeights(state=[1.0, 2.0]).matrices(4, 1)
    with pytest.raises(ProblemError, match="tracking.final"):
        TrackingWeights(final=float("nan")).matrices(4, 1)
    Q, R, Qf = TrackingWeights(state=[1, 2, 3, 4]).matrices(4, 1)
    assert np.diag(Q).tolist() == [1, 2, 3, 4] and R[0, 0] == 0.001 and Qf[0, 0] == 1e6


def test_a_rate_that_asks_for_too_many_ticks_is_refused():
    problem, result = _plan("rr_friction.yaml")
    with pytest.raises(ProblemError, match="rate"):
        tracking_gains(problem, result, rate=1e9)
    assert isinstance(tracking_gains(problem, result, rate=50.0), Gains)


# ---- the true robot and the Monte-Carlo check ---------------------------------------------------
def test_the_torque_linearization_is_the_derivative_of_the_true_robot(rng):
    """A, B of x' = (v, ABA(q, v, tau - D v)) against central differences of the plant (the
    friction included), on an arm with two passive joints and URDF friction."""
    from conftest import finite_difference

    from uaplan.closed_loop import Plant
    from uaplan.tracking import torque_linearization

    problem, _ = _plan("rrr_two_passive.yaml")
    robot = problem.robot
    plant = Plant(robot, np.ones(robot.model.njoints - 1), np.ones(robot.nv))
    x, tau = rng.normal(size=robot.state_dim), rng.normal(size=robot.m)
    A, B = torque_linearization(robot, x, tau)
    np.testing.assert_allclose(A, finite_difference(lambda v: plant.derivative(v, tau), x), atol=1e-6)
    np.testing.assert_allclose(B, finite_difference(lambda v: plant.derivative(x, v), tau), atol=1e-6)


def test_the_plant_without_error_under_the_torque_law_moves_as_the_model_says(rng):
    """ABA on the unscaled model with the friction added, under tau of the feedback law (3):
    the active joints accelerate by u and the passive ones as (4) says (Pinocchio's ABA against
    the CRBA/RNEA model of uaplan.control_system)."""
    from uaplan.closed_loop import Plant

    problem, _ = _plan("rrr_two_passive.yaml")
    robot, system = problem.robot, problem.system
    plant = Plant(robot, np.ones(robot.model.njoints - 1), np.ones(robot.nv))
    for _ in range(3):
        x, u = rng.normal(size=robot.state_dim), rng.normal(size=robot.m)
        np.testing.assert_allclose(plant.derivative(x, system.torque(x, u)), system.dynamics(x, u), atol=1e-9)


def test_monte_carlo_trials_are_reproducible_and_feedback_helps():
    from uaplan.closed_loop import ModelUncertainty, simulate_closed_loop

    problem, result = _plan("rr_friction.yaml")
    gains = tracking_gains(problem, result, rate=500.0)
    error = ModelUncertainty(0.05, 0.1, 0.01)
    one = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=7)
    two = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=7)
    other = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=8)
    for a, b in zip(one.closed_loop + one.open_loop, two.closed_loop + two.open_loop):
        np.testing.assert_array_equal(a.x, b.x)
    assert one.closed_loop[0].terminal_error != other.closed_loop[0].terminal_error
    assert one.statistics(True)["median"] < one.statistics(False)["median"]
    assert "closed" in one.table() and "open" in one.table()
    # without model error the closed loop ends where the plan does, up to the torque hold
    exact = simulate_closed_loop(problem, result, gains, trials=1, error=ModelUncertainty(0, 0, 0), rate=500.0)
    assert exact.statistics(True)["median"] < 1e-2


# ---- the command line: uaplan track and uaplan export ------------------------------------------
def _solved(tmp_path, name="rr_friction.yaml", extra=""):
    import uaplan.cli

    task = tmp_path / name
    text = open(os.path.join(EXAMPLES, name)).read().replace("../urdf/", os.path.join(os.path.dirname(EXAMPLES),
                                                                                     "urdf", ""))
    task.write_text(text + extra)
    result = tmp_path / "plan.npz"
    assert uaplan.cli.main(["solve", str(task), "-o", str(result), "--quiet"]) == 0
    return str(task), str(result)


def test_track_writes_gains_and_runs_reproducible_trials(tmp_path, capsys):
    import uaplan.cli

    task, result = _solved(tmp_path, extra="tracking: {state: 10, control: [0.01], final: 1000, rate: 400}\n")
    gains = tmp_path / "gains.npz"
    argv = ["track", task, result, "-o", str(gains), "--trials", "2", "--seed", "3", "--plot", str(tmp_path / "f")]
    assert uaplan.cli.main(argv) == 0
    first = capsys.readouterr().out
    assert "400 Hz" in first and "closed" in first and (tmp_path / "f" / "tracking.png").exists()
    assert "closed     worst margin of bound shoulder.velocity" in first
    with np.load(gains) as saved:
        assert saved["t"].shape == (801,) and saved["K"].shape == (801, 1, 4)
    assert uaplan.cli.main(argv) == 0
    assert capsys.readouterr().out.split("trial runs 4/4")[-1] == first.split("trial runs 4/4")[-1]


def test_export_csv_columns_are_the_result_files_motion(tmp_path):
    import uaplan.cli

    task, result = _solved(tmp_path)
    out = tmp_path / "plan.csv"
    assert uaplan.cli.main(["export", task, result, "-o", str(out), "--rate", "50"]) == 0
    header = out.read_text().splitlines()[0].split(",")
    assert header == ["t", "shoulder.q", "shoulder.dq", "shoulder.ddq", "shoulder.tau",
                      "elbow.q", "elbow.dq", "elbow.ddq", "elbow.tau"]
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    saved = np.load(result)
    assert table.shape == (101, 9) and table[-1, 0] == float(saved["horizon"])
    # against the result file's own motion (its grid, interpolated): q, dq, the active ddq = u,
    # the active tau, and tau = 0 on the passive elbow
    t = saved["t"]
    x, u, tau = saved["x"], saved["u"], saved["tau"]
    np.testing.assert_allclose(table[:, 1], np.interp(table[:, 0], t, x[:, 0]), atol=1e-6)
    np.testing.assert_allclose(table[:, 2], np.interp(table[:, 0], t, x[:, 1]), atol=1e-6)
    np.testing.assert_allclose(table[:, 3], np.interp(table[:, 0], t, u[:, 0]), atol=1e-9)
    np.testing.assert_allclose(table[:, 4], np.interp(table[:, 0], t, tau[:, 0]), atol=1e-4)
    np.testing.assert_allclose(table[:, 5], np.interp(table[:, 0], t, x[:, 2]), atol=1e-6)
    assert np.all(table[:, 8] == 0.0)
    out_json = tmp_path / "plan.json"
    assert uaplan.cli.main(["export", task, result, "-o", str(out_json), "--rate", "50"]) == 0
    import json

    record = json.loads(out_json.read_text())
    assert record["joint_names"] == ["shoulder", "elbow"] and len(record["points"]) == 101
    np.testing.assert_allclose(record["points"][10]["positions"], table[10, [1, 5]], rtol=1e-15)


@pytest.mark.parametrize("argv, message", [
    (["--rate", "0"], "--rate"),
    (["--rate", "1e9"], "--rate"),
    (["--trials", "-1"], "--trials"),
    (["--trials", "1000000"], "--trials"),
    (["--mass-error", "nan"], "--mass-error"),
    (["--friction-error", "2"], "--friction-error"),
    (["-o", "/dev/null"], "--output"),
])
def test_track_refuses_bad_arguments_with_exit_2_and_writes_nothing(tmp_path, capsys, argv, message):
    import uaplan.cli

    task, result = _solved(tmp_path)
    before = sorted(os.listdir(tmp_path))
    if message == "--output":  # refused by uaplan
        assert uaplan.cli.main(["track", task, result, *argv]) == 2
    else:  # refused by argparse, with its exit 2
        with pytest.raises(SystemExit) as exit_:
            uaplan.cli.main(["track", task, result, *argv])
        assert exit_.value.code == 2
    assert message in capsys.readouterr().err and sorted(os.listdir(tmp_path)) == before


@pytest.mark.parametrize("key, value", [
    ("state", "[1, 2]"), ("control", "0"), ("final", "nan"), ("rate", "0"), ("rate", "1e9"), ("gain", "1"),
    ("input", "force"), ("state", "[1, 2, 3, -4]"),
])
def test_the_tracking_section_is_validated(tmp_path, key, value):
    from uaplan.errors import TaskError

    text = open(os.path.join(EXAMPLES, "rr_friction.yaml")).read().replace(
        "../urdf/", os.path.join(os.path.dirname(EXAMPLES), "urdf", ""))
    path = tmp_path / "t.yaml"
    path.write_text(text + f"tracking: {{{key}: {value}}}\n")
    with pytest.raises(TaskError, match=f"tracking.{key}"):
        uaplan.load_task(str(path))


def test_export_refuses_a_gains_file_of_another_task(tmp_path, capsys):
    import uaplan.cli

    task, result = _solved(tmp_path)
    bad = tmp_path / "bad.npz"
    np.savez(bad, t=np.linspace(0, 1, 3), K=np.zeros((3, 2, 6)), x=np.zeros((3, 6)), u=np.zeros((3, 2)),
             tau=np.zeros((3, 2)), input=np.str_("acceleration"))
    out = tmp_path / "o.csv"
    assert uaplan.cli.main(["export", task, result, "-o", str(out), "--gains", str(bad)]) == 2
    assert "K must be" in capsys.readouterr().err and not out.exists()
