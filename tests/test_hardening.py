"""Hostile input: each bug of the hardening issue as a regression test.

Every refusal is checked for exit 2, one short message naming the file (or option), the key
and the value, no traceback, and no file written.  Outputs are checked against the devices,
directories, FIFOs and inputs they must never replace; sizes against the documented limits.
"""

import copy
import math
import os
import stat

import numpy as np
import pytest
import yaml

import uaplan
from conftest import EXAMPLES, PR_TASK, URDF, rr_robot
from uaplan import limits
from uaplan.cli import main
from uaplan.result import RESULT_SAMPLES
from uaplan.errors import OutputError, ProblemError
from uaplan.outputs import check_output_file, write_atomically

#: A fast PR-bar task (200 steps, a handful of iterations): the base the tests change.
BASE = copy.deepcopy(PR_TASK)
BASE["solver"].update(max_iterations=3)


def task_file(tmp_path, change=None, name="task.yaml", text=None):
    path = tmp_path / name
    if text is None:
        data = copy.deepcopy(BASE)
        if change is not None:
            change(data)
        text = yaml.safe_dump(data)
    path.write_text(text)
    return str(path)


def refused(capsys, argv, *fragments, tmp_path=None, keep=()):
    """main(argv) exits 2 with one short message holding the fragments; nothing new written."""
    before = None if tmp_path is None else sorted(os.listdir(tmp_path))
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err
    assert "Traceback" not in err and "internal error" not in err, err
    assert err.startswith("uaplan: error: ") or err.startswith("usage:"), err
    assert len(err) < 1500, err
    for fragment in fragments:
        assert fragment in err, err
    if before is not None:
        assert sorted(os.listdir(tmp_path)) == before
    return err


# ------------------------------------------------------------------------------------------------
# 1. writing where it must not
def test_devices_directories_fifos_and_inputs_are_never_outputs(tmp_path, capsys):
    task = task_file(tmp_path)
    for target in ("/dev/null", "/dev/zero"):
        with pytest.raises(OutputError, match="is a device"):
            check_output_file("--output", target)
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    refused(capsys, ["solve", task, "-o", str(fifo)], "--output", "is a FIFO", tmp_path=tmp_path)
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    refused(capsys, ["solve", task, "-o", str(tmp_path)], "is a directory", tmp_path=tmp_path)
    refused(capsys, ["solve", task, "-o", ""], "not empty", tmp_path=tmp_path)
    refused(capsys, ["solve", task, "-o", str(tmp_path / "no" / "r.npz")], "does not exist", tmp_path=tmp_path)
    text = open(task).read()
    refused(capsys, ["solve", task, "-o", task], "is an input of this command", tmp_path=tmp_path)
    refused(capsys, ["solve", task, "--html", task], "is an input of this command", tmp_path=tmp_path)
    link = tmp_path / "link.yaml"
    link.symlink_to(task)
    refused(capsys, ["solve", task, "-o", str(link)], "is an input of this command", tmp_path=tmp_path)
    assert open(task).read() == text


def test_play_and_plot_never_overwrite_their_inputs(tmp_path, capsys):
    task = task_file(tmp_path)
    result = tmp_path / "r.npz"
    assert main(["solve", task, "-o", str(result), "--quiet"]) in (0, 1)
    capsys.readouterr()
    data = result.read_bytes()
    refused(capsys, ["play", task, str(result), "--html", task], "is an input", tmp_path=tmp_path)
    refused(capsys, ["play", task, str(result), "--html", str(result)], "is an input", tmp_path=tmp_path)
    refused(capsys, ["plot", task, str(result), "--out", task], "not a directory", tmp_path=tmp_path)
    assert result.read_bytes() == data


def test_a_symlink_is_followed_to_its_regular_file(tmp_path, capsys):
    task = task_file(tmp_path)
    real = tmp_path / "real.npz"
    real.write_bytes(b"old")
    link = tmp_path / "link.npz"
    link.symlink_to(real)
    assert main(["solve", task, "-o", str(link), "--quiet"]) in (0, 1)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert uaplan.load_result(str(real)).t.size == RESULT_SAMPLES + 1
    assert sorted(os.listdir(tmp_path)) == ["link.npz", "real.npz", "task.yaml"]


@pytest.mark.parametrize("umask", [0o022, 0o077])
def test_outputs_take_the_umask_mode(tmp_path, capsys, umask):
    task = task_file(tmp_path)
    old = os.umask(umask)
    try:
        assert main(["solve", task, "-o", str(tmp_path / "r.npz"), "--plot", str(tmp_path / "figs"),
                     "--quiet"]) in (0, 1)
    finally:
        os.umask(old)
    for path in [tmp_path / "r.npz", *(tmp_path / "figs").iterdir()]:
        assert stat.S_IMODE(os.stat(path).st_mode) == 0o666 & ~umask, path


def test_an_interrupted_write_leaves_the_previous_file_and_no_temporary(tmp_path):
    target = tmp_path / "out.npz"
    target.write_bytes(b"previous")

    def write(f):
        f.write(b"half a file")
        raise KeyboardInterrupt  # Ctrl-C, or the command line's SIGTERM (a KeyboardInterrupt)

    with pytest.raises(KeyboardInterrupt):
        write_atomically(str(target), write)
    assert target.read_bytes() == b"previous" and os.listdir(tmp_path) == ["out.npz"]


def test_a_missing_mesh_is_refused_before_anything_is_written(tmp_path, capsys):
    urdf = tmp_path / "pr_mesh.urdf"
    text = open(os.path.join(URDF, "pr.urdf")).read()
    start = text.index("<geometry>", text.index("<visual>"))
    end = text.index("</geometry>", start) + len("</geometry>")
    urdf.write_text(text[:start] + '<geometry><mesh filename="missing_part.stl"/></geometry>' + text[end:])
    task = task_file(tmp_path, lambda d: d["robot"].update(urdf=str(urdf)))
    refused(capsys, ["solve", task, "-o", str(tmp_path / "r.npz"), "--plot", str(tmp_path / "figs"),
                     "--html", str(tmp_path / "m.html")], "missing_part.stl", tmp_path=tmp_path)


# ------------------------------------------------------------------------------------------------
# 2. sizes without limits, 4. messages that print everything, 5. tracebacks, 6. accepted silently
SOLVER = lambda **kw: (lambda d: d["solver"].update(kw))  # noqa: E731
CONTROL = lambda **kw: (lambda d: d["control"].update(kw))  # noqa: E731


@pytest.mark.parametrize("change, key, fragment", [
    (CONTROL(harmonics=1_000_000_000), "control.harmonics", "at most 100"),
    (SOLVER(steps=1_000_000_000), "solver.steps", "a positive integer and at most 100000"),
    (SOLVER(segments=100_000), "solver.segments", "a positive integer and at most 64"),
    (SOLVER(segments=2000), "solver.segments", "a positive integer and at most 64"),
    (lambda d: d.update(horizon=1e9), "horizon", "must be in [0.001, 100] s"),
    (lambda d: d.update(horizon=1e-12), "horizon", "must be in [0.001, 100] s"),
    (SOLVER(tolerance=1e-12), "solver.tolerance", "in [1e-10, 0.01]"),
    (SOLVER(tolerance=1e10), "solver.tolerance", "in [1e-10, 0.01]"),
    (SOLVER(regularization=1e308), "solver.regularization", "in (0, 1e+06]"),
    (SOLVER(max_iterations=10**7), "solver.max_iterations", "a positive integer and at most 100000"),
    (SOLVER(refinements=1000), "solver.refinements", "an integer >= 0 and at most 10"),
    (SOLVER(steps=1), "solver.steps", "at least the 9 basis functions"),
    (SOLVER(integrator=["rk4"]), "solver.integrator", "must be one of rk4"),
    (SOLVER(kernel={"a": 1}), "solver.kernel", "must be one of auto"),
    (CONTROL(basis=["fourier"]), "control.basis", "unknown basis"),
    (lambda d: d["bounds"][0].update(quantity=["position"]), "bounds[0].quantity", "must be one of position"),
    (lambda d: d["bounds"][0].update(joint=["cart"]), "bounds[0].joint", "must be a joint name"),
    (lambda d: d["bounds"].extend([d["bounds"][0]] * 5000), "bounds[1]", "repeats bounds[0] on cart.position"),
    (lambda d: d["bounds"].extend([d["bounds"][0]] * 20000), "bounds", "more than 10000 entries"),
    (lambda d: d.update(bounds=[{"joint": "all", "quantity": "velocity", "upper": 10 + k} for k in range(200)]),
     "bounds", "expands to more than 256 bounds"),
    (lambda d: d["bounds"].extend([d["bounds"][0]] * 2), "bounds[1]", "repeats bounds[0] on cart.position"),
    (lambda d: d["bounds"].append({"joint": "cart", "quantity": "acceleration", "lower": -1}), None, None),
    (lambda d: d["goal"].update(cart=[10 ** 400, 0]), "goal.cart[0]", "too large for a floating-point"),
    (lambda d: d["goal"].update(cart=["(-8)**(1/3)", 0]), "goal.cart[0]", "not real"),
    (lambda d: d["goal"].update(cart=["+".join(["1"] * 1000), 0]), "goal.cart[0]", "longer than 200"),
    (lambda d: d["goal"].update(cart=["-" * 150 + "1", 0]), "goal.cart[0]", "more than 64 terms"),
    (lambda d: d["goal"].update(cart=["(" * 99 + "0" + ")" * 99, 0]), None, None),
    (lambda d: d["goal"].update(cart=["-".join(["pi"] * 40), 0]), "goal.cart[0]", "more than 64 terms"),
    (lambda d: d["goal"].update(cart=["10.0**400", 0]), "goal.cart[0]", "overflows"),
    (lambda d: d["goal"].update(cart=["1/0", 0]), "goal.cart[0]", "divides by zero"),
])
def test_bad_values_are_refused_with_key_and_value(tmp_path, capsys, change, key, fragment):
    task = task_file(tmp_path, change)
    if key is None:  # accepted: a control bound on an active joint, a nested but short expression
        assert main(["check", task]) in (0, 1)
        assert "Traceback" not in capsys.readouterr().err
        return
    err = refused(capsys, ["check", task], f"{task}: {key}", fragment)
    assert err.count("\n") == 1


def test_huge_integers_in_yaml_are_refused_not_tracebacks(tmp_path, capsys):
    task = task_file(tmp_path, text=yaml.safe_dump(BASE).replace("horizon: 1.0", "horizon: " + "9" * 5000))
    refused(capsys, ["check", task], task, "YAML cannot read")


def test_a_yaml_alias_bomb_gives_a_short_message_fast(tmp_path, capsys):
    levels = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    levels += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 9)]
    text = yaml.safe_dump(BASE) + "\n".join(levels) + "\n"
    text = text.replace("initial: [", "initial: *a8\n  old_initial: [")
    task = task_file(tmp_path, text=text.replace("a0:", "x_a0:"))
    err = refused(capsys, ["check", task], task)
    assert len(err) < 600


def test_duplicate_keys_are_refused(tmp_path, capsys):
    text = yaml.safe_dump(BASE).replace("horizon: 1.0", "horizon: 1.0\nhorizon: 2.0")
    refused(capsys, ["check", task_file(tmp_path, text=text)], "found the key 'horizon' twice")


def test_empty_and_non_regular_task_files(tmp_path, capsys):
    empty = tmp_path / "empty.yaml"
    empty.write_text("# nothing\n")
    refused(capsys, ["check", str(empty)], f"{empty}: task file is empty")
    refused(capsys, ["check", str(tmp_path)], f"{tmp_path}: task file is a directory")
    big = tmp_path / "big.yaml"
    big.write_text("# " + "x" * limits.TASK_FILE_BYTES)
    refused(capsys, ["check", str(big)], "more than the limit")


def test_urdf_that_is_a_directory_or_unparsable_is_named_quietly(tmp_path, capfd):
    task = task_file(tmp_path, lambda d: d["robot"].update(urdf=str(tmp_path)))
    assert main(["check", task]) == 2
    assert "is a directory" in capfd.readouterr().err
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'></joint></robot>")
    task = task_file(tmp_path, lambda d: d["robot"].update(urdf=str(broken)))
    assert main(["check", task]) == 2
    err = capfd.readouterr().err  # at the file descriptor: urdfdom writes there, not sys.stderr
    assert err.startswith("uaplan: error: ") and err.count("\n") == 1, err


def test_negative_damping_and_mass_in_the_urdf_are_refused(tmp_path, capsys):
    text = open(os.path.join(URDF, "pr.urdf")).read()
    for name, old, new, fragment in (
        ("damped.urdf", '<dynamics damping="0"', '<dynamics damping="-0.5"', 'damping="-0.5"'),
        ("heavy.urdf", '<mass value="0.1"/>', '<mass value="-0.1"/>', "has mass -0.1"),
        ("stiff.urdf", '<dynamics damping="0"', '<dynamics damping="1e308"', "must be in [0, 1000]"),
    ):
        assert old in text
        urdf = tmp_path / name
        urdf.write_text(text.replace(old, new, 1))
        task = task_file(tmp_path, lambda d: (d["robot"].update(urdf=str(urdf)), d["robot"].pop("friction")))
        refused(capsys, ["check", task], "robot.urdf", fragment)


def test_an_absurd_friction_is_refused_before_a_minute_of_stiff_re_simulation(tmp_path, capsys):
    """Found by the sweep fuzzer: friction 1e308 planned, then spent the re-simulation's minute."""
    task = task_file(tmp_path, lambda d: d["robot"].update(friction={"pendulum": 1e308}))
    refused(capsys, ["solve", task], "robot.friction.pendulum", "[0, 1000]")
    task = task_file(tmp_path, lambda d: d["robot"].update(friction={"pendulum": 1000.0}))
    assert main(["check", task]) in (0, 1)


def test_a_floating_joint_names_the_urdf_and_its_sizes(tmp_path, capsys):
    urdf = tmp_path / "floating.urdf"
    text = open(os.path.join(URDF, "pr.urdf")).read()
    urdf.write_text(text.replace('type="prismatic"', 'type="floating"', 1))
    err = refused(capsys, ["check", task_file(tmp_path, lambda d: d["robot"].update(urdf=str(urdf)))],
                  "robot.urdf", "nq=7, nv=6")
    assert "{jm" not in err


def test_a_passive_acceleration_bound_reads_well(tmp_path, capsys):
    bound = {"joint": "pendulum", "quantity": "acceleration", "lower": -1, "upper": 1}
    refused(capsys, ["check", task_file(tmp_path, lambda d: d["bounds"].append(bound))],
            "only active joints have an acceleration to bound")


def test_a_joint_all_refusal_names_the_file_entry(tmp_path, capsys):
    bound = {"joint": "all", "quantity": "position", "lower": -0.5, "upper": 0.5}
    refused(capsys, ["check", task_file(tmp_path, lambda d: d.update(bounds=[bound]))],
            "bounds[0] = ", "pendulum.position = -1.5708 is not strictly inside")


def test_seed_and_restarts_out_of_range_exit_two(tmp_path, capsys):
    task = task_file(tmp_path)
    for argv in (["--seed", "-1"], ["--seed", str(2**40)], ["--restarts", "0"], ["--restarts", "100000"]):
        with pytest.raises(SystemExit) as info:
            main(["solve", task, *argv])
        assert info.value.code == 2
        assert "must be" in capsys.readouterr().err


# ------------------------------------------------------------------------------------------------
# 8. the Python API: one UaplanError subclass naming the argument and the value
@pytest.mark.parametrize("call, argument", [
    (lambda: uaplan.Robot.from_urdf(None, ["elbow"]), "urdf"),
    (lambda: uaplan.Robot.from_urdf(os.path.join(URDF, "rr.urdf"), [3]), "passive"),
    (lambda: uaplan.Robot.from_urdf(os.path.join(URDF, "rr.urdf"), ["elbow"], friction=[0.1]), "friction"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, 0, 0], "fourier"), "basis"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0)), "start"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0),
                            settings={"tolerance": 5}), "settings.tolerance"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0),
                            settings={"tolerence": 1e-6}), "settings.tolerence"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0),
                            bounds=[(0, -1, 1)]), "bounds[0]"),
    (lambda: uaplan.Problem(rr_robot(), [0, 0, 0.5, 0], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0),
                            initial=[1, 2]), "initial"),
    (lambda: uaplan.Bound(0, "low", 1.0), "lower"),
    (lambda: uaplan.Bound(0, None, None), "lower"),
    (lambda: uaplan.FrameGoal(rr_robot(), "tip", [0.0, 0.8]), "position"),
    (lambda: uaplan.FrameGoal(rr_robot(), "tip", [0.0, math.nan, 0.0]), "position"),
    (lambda: uaplan.FourierBasis(10**9, 1.0), "harmonics"),
    (lambda: uaplan.FourierBasis(4, 1e9), "horizon"),
    (lambda: uaplan.plan(uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml"))), "problem"),
    (lambda: uaplan.plan(uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem, restarts=0),
     "restarts"),
    (lambda: uaplan.plan(uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem, seed=-1), "seed"),
    (lambda: uaplan.verify(uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem, np.zeros(3)),
     "lam"),
    (lambda: uaplan.SolverSettings(integrator=["rk4"]), "integrator"),
    (lambda: uaplan.SolverSettings(steps=10**9, pieces=(10**9,)), "steps"),
    (lambda: uaplan.SolverSettings(steps=100_000, pieces=(1,) * 100_000), "pieces"),
    (lambda: uaplan.SolverSettings(steps=40, pieces=[20, 20]), "pieces"),
    (lambda: uaplan.SolverSettings(grow_obstacles=10**9), "grow_obstacles"),
])
def test_api_errors_name_the_argument(call, argument):
    with pytest.raises(ProblemError) as info:
        call()
    assert info.value.argument == argument, info.value
    assert len(str(info.value)) < 400


def test_api_accepts_the_forms_a_user_writes():
    robot = uaplan.Robot.from_urdf(__import__("pathlib").Path(URDF) / "rr.urdf", "elbow")
    assert [j.name for j in robot.passive_joints] == ["elbow"]
    problem = uaplan.Problem(robot, [0, 0, 0.5, 0], [0, 0, 0, 0], uaplan.FourierBasis(2, 1.0), bounds=None,
                             settings={"steps": 50})
    assert problem.bounds == () and problem.settings.steps == 50
    assert uaplan.Bound(0, None, 1.0).lower == -math.inf


# ------------------------------------------------------------------------------------------------
# result files given to plot and play
def _saved(tmp_path, capsys, change=None, name="task.yaml"):
    task = task_file(tmp_path, change, name=name)
    result = tmp_path / (name + ".npz")
    assert main(["solve", task, "-o", str(result), "--quiet"]) in (0, 1)
    capsys.readouterr()
    return task, result


def _rewrite(path, **changes):
    with np.load(path) as data:
        arrays = dict(data)
    arrays.update(changes)
    np.savez(path, **arrays)


def test_broken_result_files_are_refused_before_any_figure(tmp_path, capsys):
    task, result = _saved(tmp_path, capsys)
    figs = str(tmp_path / "figs")
    cases = {
        "empty.npz": lambda p: p.write_bytes(b""),
        "truncated.npz": lambda p: p.write_bytes(result.read_bytes()[:3000]),
        "bare.npz": lambda p: np.save(open(p, "wb"), np.zeros(3)),
        "lengths.npz": lambda p: (p.write_bytes(result.read_bytes()), _rewrite(p, x=np.zeros((5, 4)))),
        "nan.npz": lambda p: (p.write_bytes(result.read_bytes()), _rewrite(p, x=np.full((201, 4), np.nan))),
        "old.npz": lambda p: np.savez(p, t=np.zeros(3)),
        "pickle.npz": lambda p: np.savez(p, t=np.array([object()], dtype=object)),
    }
    for name, make in cases.items():
        path = tmp_path / name
        make(path)
        assert main(["plot", task, str(path), "--out", figs]) == 2, name
        err = capsys.readouterr().err
        assert err.startswith(f"uaplan: error: {path}: ") and "Traceback" not in err, err
        assert not os.path.exists(figs)


def test_a_forged_array_header_or_zip_bomb_is_refused_without_allocating(tmp_path, capsys):
    import zipfile

    task, result = _saved(tmp_path, capsys)
    forged = tmp_path / "forged.npz"
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (4000000000000,), }"
    header += b" " * (117 - len(header)) + b"\n"
    with zipfile.ZipFile(forged, "w") as z:
        z.writestr("t.npy", b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + b"\0" * 64)
    bomb = tmp_path / "bomb.npz"
    with zipfile.ZipFile(bomb, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for k in range(3):
            z.writestr(f"a{k}.npy", b"\0" * (limits.RESULT_ARRAY_BYTES // 2))
    for path, fragment in ((forged, "announces"), (bomb, "unpacks to")):
        assert main(["plot", task, str(path), "--out", str(tmp_path / "figs")]) == 2
        assert fragment in capsys.readouterr().err


def test_a_result_of_another_robot_or_task_is_refused(tmp_path, capsys):
    task, result = _saved(tmp_path, capsys)
    lighter = tmp_path / "pr_light.urdf"
    lighter.write_text(open(os.path.join(URDF, "pr.urdf")).read().replace('<mass value="0.1"/>',
                                                                           '<mass value="0.12"/>', 1))
    other = task_file(tmp_path, lambda d: d["robot"].update(urdf=str(lighter)), name="other.yaml")
    refused(capsys, ["plot", other, str(result), "--out", str(tmp_path / "figs")], "was planned for another task")
    # solver settings are not part of what a result was planned for
    again = task_file(tmp_path, lambda d: d["solver"].update(steps=300), name="again.yaml")
    assert main(["plot", again, str(result), "--out", str(tmp_path / "figs")]) == 0


def test_restarts_report_this_plan_and_all_attempts(tmp_path, capsys):
    task = os.path.join(EXAMPLES, "rr_friction_restarts.yaml")
    problem = uaplan.load_task(task).problem.with_settings(max_iterations=20, refinements=0)
    result = uaplan.plan(problem, restarts=4)
    assert result.attempts >= 2 and result.total_iterations > result.iterations
    assert result.total_elapsed > result.elapsed
    assert f"{result.iterations} in this plan, {result.total_iterations} in all" in result.summary()


# ------------------------------------------------------------------------------------------------
# 2. refinement stops when it stops helping; 3. the re-simulation's budget; 10. reports that agree
def test_refinement_stops_when_a_finer_grid_does_not_help(monkeypatch):
    from uaplan import planner, refinement

    problem = uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=100)
    real = planner.verify
    grids = []

    def stuck(problem, lam):  # a re-simulation whose error floor no grid can beat
        grids.append(problem.settings.steps)
        v = real(problem, lam)
        return v._replace(terminal_error=1e-3)

    monkeypatch.setattr(planner, "verify", stuck)
    result = refinement.solve_refining(problem)
    assert result.status is uaplan.Status.UNVERIFIED
    assert len(grids) == 2 and result.refinements == 1, grids  # one try, then no more


def test_the_resimulation_budgets_report_unverified_with_their_limits(monkeypatch):
    import time

    problem = uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem
    plan = uaplan.plan(problem)
    methods = ("scipy", "compiled") if uaplan.kernel.compiled_available() else ("scipy",)
    monkeypatch.setattr(limits, "RESIMULATION_STEPS", 10)  # the verified plan needs more steps than that
    for method in methods:
        v = uaplan.verify(problem, plan.lam, method=method)
        assert not v.success and "needs more than 10 adaptive steps" in v.message, (method, v.message)
    monkeypatch.setattr(limits, "RESIMULATION_STEPS", 1_000_000)
    monkeypatch.setattr(limits, "RESIMULATION_SECONDS", 0.2)
    lam = np.full(problem.parameter_size, 1e7)  # minutes of adaptive steps without the budget
    for method in methods:
        started = time.monotonic()
        v = uaplan.verify(problem, lam, method=method)
        assert not v.success and "takes longer than 0.2 s" in v.message, (method, v.message)
        assert time.monotonic() - started < 5


def test_iteration_numbers_agree_after_the_handover():
    problem = uaplan.load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem.with_settings(segments=4)
    reports = []
    result = uaplan.plan(problem, callback=reports.append)
    assert result.success
    restarts = [r for r in reports if r.restart]
    assert len(restarts) == 1 and restarts[0].phase == "single shooting"
    assert reports[-1].iteration == result.iterations
    assert [r.iteration for r in reports if not r.restart and r.step > 0] == list(range(1, result.iterations + 1))
    assert len(result.error_norms) == result.iterations + 2  # lambda0 and the handover's start


def test_a_bound_with_a_negligible_penalty_judges_a_step_on_its_rows_but_refuses_an_escape_across_it():
    """The three-link arm (two passive joints) reaching the example's goal point with every joint at
    rest: at lambda0 a velocity bound of 9 rad/s has a penalty of about 1e-236, so the penalty row
    is left out of J.  Without the bound the first step is an uphill escape (its end-point error
    rises) that crosses the bound far; with it, that escape is refused (step_search.PENALTY_JUMP,
    issue #33), whatever the regularization, and the step taken stays near the bound."""
    from uaplan.step_search import PENALTY_JUMP

    example = uaplan.load_task(os.path.join(EXAMPLES, "rrr_two_passive.yaml")).problem
    target = uaplan.FrameGoal(example.robot, "link3", [0, 0, 0], point=[0.3, 0, 0]).point_position(example.goal)

    def first_steps(bounds, regularization=1e-6):
        data = {"robot": {"urdf": os.path.join(URDF, "rrr.urdf"), "passive": ["elbow", "wrist"]}, "horizon": 3.0,
                "start": {"shoulder": [0, 0], "elbow": ["pi/4", 0], "wrist": [0, 0]},
                "goal": {"frame": "link3", "point": [0.3, 0, 0], "position": [float(v) for v in target],
                         "axes": ["x", "y"], "rest": "all"},
                "control": {"harmonics": 5},
                "solver": {"integrator": "rk8", "steps": 150, "max_iterations": 2, "refinements": 0,
                           "regularization": regularization}}
        if bounds:
            data["bounds"] = bounds
        reports = []
        problem = uaplan.task_from_mapping(data).problem
        uaplan.plan(problem, callback=reports.append)
        return [(r.step, round(r.end_point_error, 12), r.penalty) for r in reports], problem

    free, _ = first_steps(None)
    assert free[1][0] > 0 and free[1][1] > free[0][1]  # the unbounded first step is an uphill escape
    velocity = [{"joint": "all", "quantity": "velocity", "lower": -9, "upper": 9}]
    for regularization in (1e-12, 1e-6, 1.0):
        bounded, problem = first_steps(velocity, regularization)
        goal = problem.settings.penalty_target * problem.settings.tolerance
        assert bounded[0][:2] == free[0][:2]  # the same lambda0
        assert bounded[1][:2] != free[1][:2]  # the escape across the bound refused ...
        assert bounded[1][2] <= PENALTY_JUMP * max(goal, bounded[0][2])  # ... the step taken stays near it


# ------------------------------------------------------------------------------------------------
# 1., 3. signals: Ctrl-C and SIGTERM end a run quickly, inside C++ too, and leave no debris
def _meshcat_servers() -> set[int]:
    pids = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                cmdline = open(f"/proc/{entry}/cmdline", "rb").read()
            except OSError:
                continue
            if b"zmqserver" in cmdline:
                pids.add(int(entry))
    return pids


def _start(argv, cwd):
    import subprocess
    import sys

    return subprocess.Popen([sys.executable, "-m", "uaplan.cli", *argv], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def test_ctrl_c_stops_a_long_run_within_seconds_and_keeps_the_previous_result(tmp_path):
    import signal
    import time

    task = task_file(tmp_path, lambda d: (d["control"].update(initial=[1e7] * 9),
                                          d["solver"].update(max_iterations=1, refinements=0)))
    output = tmp_path / "r.npz"
    output.write_bytes(b"previous result")
    process = _start(["solve", task, "-o", str(output), "--quiet"], str(tmp_path))
    time.sleep(4.0)  # inside the planner or the compiled re-simulation by now
    assert process.poll() is None, process.communicate()
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=30)
    assert time.monotonic() - sent < 3.0
    assert process.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    assert output.read_bytes() == b"previous result"
    assert sorted(os.listdir(tmp_path)) == ["r.npz", "task.yaml"]


def test_sigterm_ends_playback_and_its_meshcat_server(tmp_path, capsys):
    import signal
    import time

    task = task_file(tmp_path)
    result = tmp_path / "r.npz"
    assert main(["solve", task, "-o", str(result), "--quiet"]) in (0, 1)
    before = _meshcat_servers()
    process = _start(["play", task, str(result), "--loops", "1000"], str(tmp_path))
    deadline = time.monotonic() + 60
    line = ""
    while "meshcat viewer" not in line and time.monotonic() < deadline:
        line = process.stdout.readline()
    assert "meshcat viewer" in line
    assert _meshcat_servers() - before, "the playback's meshcat server is running"
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=20)
    assert process.returncode == 143 and "terminated" in err and "Traceback" not in err
    time.sleep(0.5)
    assert not (_meshcat_servers() - before), "the meshcat server outlived uaplan play"


def test_ctrl_c_inside_the_compiled_resimulation(tmp_path):
    """lambda0 = 1e7 makes the compiled DOP853 take minutes (its budget is a minute): Ctrl-C must
    end it within a second or two, as a KeyboardInterrupt raised out of the C++ loop."""
    import signal
    import subprocess
    import sys
    import time

    if not uaplan.kernel.compiled_available():
        pytest.skip("the compiled kernel is not built")
    script = (
        "import numpy as np, uaplan, sys\n"
        f"p = uaplan.load_task({os.path.join(EXAMPLES, 'rr_friction.yaml')!r}).problem\n"
        "print('start', flush=True)\n"
        "try:\n"
        "    uaplan.verify(p, np.full(p.parameter_size, 1e7), method='compiled')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', flush=True); sys.exit(130)\n"
        "print('finished', flush=True)\n"
    )
    process = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, cwd=str(tmp_path))
    assert process.stdout.readline().strip() == "start"
    time.sleep(3.0)  # well inside the re-simulation
    assert process.poll() is None
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=30)
    assert time.monotonic() - sent < 2.0, "Ctrl-C took too long inside C++"
    assert process.returncode == 130 and "interrupted" in out, (out, err)


def test_refinement_never_outgrows_the_grid_limits(monkeypatch):
    """A refined grid that would pass the grid-table limit is not tried: the plan is reported
    unverified instead of the run failing with an error after the work."""
    problem = uaplan.load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=30)
    monkeypatch.setattr(limits, "GRID_TABLE", 30 * 4 * 9)  # the 30-step RK4 grid fits, no finer one
    result = uaplan.plan(problem)
    assert result.status is uaplan.Status.UNVERIFIED and result.refinements == 0
    assert result.problem.settings.steps == 30


@pytest.mark.parametrize("solver", [{}, {"steps": 60}])  # automatic (multiple shooting first), pinned
def test_an_objective_task_whose_first_motion_is_not_finite_reports_it(tmp_path, capsys, solver):
    # found by the fuzz suite: the summary read lambda0's cost from an empty history
    data = yaml.safe_load(open(os.path.join(EXAMPLES, "rr_min_effort.yaml")))
    data["robot"]["urdf"] = os.path.join(EXAMPLES, data["robot"]["urdf"])
    data["start"]["elbow"][1] = 1e308
    data["solver"] = solver
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    assert main(["solve", str(task), "-o", str(tmp_path / "r.npz")]) == 1
    out = capsys.readouterr().out
    assert "diverged" in out and "re-simulation: the motion is not finite" in out


def test_an_inertia_near_the_largest_float_is_refused_not_raised(tmp_path):
    """iyy = -1e308 made LAPACK's eigenvalue solver fail to converge (a LinAlgError traceback):
    the tensor is now judged on its eigenvalues scaled to its largest entry."""
    import re

    from uaplan import ModelError, Robot

    text = open(os.path.join(URDF, "rr.urdf")).read()
    bad = tmp_path / "r.urdf"
    bad.write_text(re.sub(r'iyy="[^"]*"', 'iyy="-1e308"', text, count=1))
    with pytest.raises(ModelError, match="not positive semi-definite"):
        Robot.from_urdf(str(bad), ["elbow"])
