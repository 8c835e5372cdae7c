"""Sweep files: values, combinations, continuation chains and the refusal of bad input."""

import math
import os

import numpy as np
import pytest
import yaml

from conftest import DATA, EXAMPLES
from uaplan import limits
from uaplan.cli import main
from uaplan.errors import TaskError
from uaplan.sweep import Sweep, assign, load_sweep, parse_path, sweep_from_mapping, validate

BASE = os.path.join(EXAMPLES, "pr_friction.yaml")


def sweep(**vary_and_more):
    data = {"task": BASE, **vary_and_more}
    return sweep_from_mapping(data, EXAMPLES)


def test_a_range_includes_both_ends_and_a_list_of_lists_sweeps_a_list_valued_key():
    s = sweep(vary={"goal.pendulum[0]": {"from": 1.2, "to": 1.9, "num": 8},
                    "goal.pendulum": [[1.5, 0.0], ["pi/2", 0.1]]})
    assert s.values[0][0] == 1.2 and s.values[0][-1] == 1.9 and len(s.values[0]) == 8
    np.testing.assert_allclose(np.diff(s.values[0]), 0.1, rtol=1e-12)
    tasks = s.tasks()
    assert len(tasks) == 16
    # the second key replaces the whole list after the first set its entry: the last one written wins
    assert tasks[1].data["goal"]["pendulum"] == ["pi/2", 0.1]
    assert sweep(vary={"horizon": {"from": 1.0, "to": 2.0, "num": 1}}).values == ((1.0,),)


def test_random_samples_are_seeded_in_range_and_one_stream_per_key():
    spec = {"uniform": [0.8, 1.2], "samples": 50}
    a = sweep(vary={"horizon": spec}, seed=3, combine="zip")
    b = sweep(vary={"horizon": spec}, seed=3, combine="zip")
    c = sweep(vary={"horizon": spec}, seed=4, combine="zip")
    assert a.values == b.values != c.values
    assert all(0.8 <= v <= 1.2 for v in a.values[0])
    # adding a second key leaves the first key's samples as they were
    d = sweep(vary={"horizon": spec, "robot.friction.pendulum": {"uniform": [0, 0.02], "samples": 50}},
              seed=3, combine="zip")
    assert d.values[0] == a.values[0] and len(d) == 50


def test_grid_order_and_continuation_chains():
    s = sweep(vary={"goal.pendulum[0]": [1.4, 1.5, 1.6], "robot.friction.pendulum": [0.0, 0.02]})
    assert s.combinations() == [(1.4, 0.0), (1.4, 0.02), (1.5, 0.0), (1.5, 0.02), (1.6, 0.0), (1.6, 0.02)]
    assert s.continuation == "goal.pendulum[0]"
    assert s.chains() == [[0, 2, 4], [1, 3, 5]]
    along_second = s.replace(continuation="robot.friction.pendulum")
    assert along_second.chains() == [[0, 1], [2, 3], [4, 5]]
    assert s.replace(continuation=None).chains() == [[i] for i in range(6)]
    assert sweep(vary={"horizon": [1.0, 1.1]}, continuation="none").continuation is None
    # every task is in exactly one chain, whatever the key
    for key in s.keys:
        flat = sorted(i for chain in s.replace(continuation=key).chains() for i in chain)
        assert flat == list(range(len(s)))


def test_assign_creates_missing_mappings_and_refuses_a_missing_index():
    data = {"robot": {"urdf": "x"}, "goal": {"pendulum": [1, 0]}}
    assign(data, parse_path("robot.friction.pendulum"), 0.1, "robot.friction.pendulum")
    assert data["robot"]["friction"] == {"pendulum": 0.1}
    with pytest.raises(TaskError, match=r"index 2 is not in the base task's goal.pendulum, which is a list of 2"):
        assign(data, parse_path("goal.pendulum[2]"), 1.0, "goal.pendulum[2]")
    with pytest.raises(TaskError, match="is not a mapping"):
        assign(data, parse_path("goal.pendulum.x"), 1.0, "goal.pendulum.x")


@pytest.mark.parametrize("path, message", [
    ("nothing.here", "must start with a task-file section"),
    ("goal..x", "must be a task-file key path"),
    ("goal[a]", "must be a task-file key path"),
    ("", "must be a task-file key path"),
    (".".join(["goal"] * 20), "nested too deeply"),
])
def test_bad_key_paths_are_refused(path, message):
    with pytest.raises(TaskError, match=message):
        parse_path(path)


@pytest.mark.parametrize("extra, key, message", [
    ({"vary": {}}, "vary", "at least one"),
    ({"vary": {"horizon": []}}, "vary.horizon", "at least one value"),
    ({"vary": {"horizon": {"from": 1, "to": 2}}}, "vary.horizon", "a range"),
    ({"vary": {"horizon": {"from": 1, "to": 2, "num": 0}}}, "vary.horizon.num", "positive integer"),
    ({"vary": {"horizon": {"from": 1, "to": 2, "num": 10**9}}}, "vary.horizon.num", "at most"),
    ({"vary": {"horizon": {"uniform": [2, 1], "samples": 3}}}, "vary.horizon.uniform", "low <= high"),
    ({"vary": {"horizon": [1.0]}, "combine": "star"}, "combine", "grid, zip"),
    ({"vary": {"horizon": [1.0, 1.1], "start.cart": [[0, 0]]}, "combine": "zip"}, "vary", "same number"),
    ({"vary": {"horizon": [1.0]}, "combine": "zip", "continuation": "horizon"}, "continuation", "needs combine: grid"),
    ({"vary": {"horizon": [1.0]}, "continuation": "goal"}, "continuation", "one of the varied keys"),
    ({"vary": {"horizon": [1.0]}, "seed": -1}, "seed", "integer"),
    ({"vary": {"horizon": [1.0]}, "extra": 1}, "extra", ""),
    ({"vary": {"horizon": {"from": 1, "to": 2, "num": 200}, "start.cart[0]": {"from": 0, "to": 0.1, "num": 200}}},
     "vary", "more than the limit"),
])
def test_bad_sweeps_are_refused_with_the_key(extra, key, message):
    with pytest.raises(TaskError) as info:
        sweep(**extra)
    assert info.value.key == key and message in str(info.value)


def test_a_value_that_makes_an_invalid_task_is_refused_with_the_key_the_value_and_the_task():
    s = sweep(vary={"horizon": [1.0, -1.0]})
    with pytest.raises(TaskError) as info:
        validate(s)
    assert info.value.key == "vary" and info.value.value == {"horizon": -1.0}
    assert "gives task 1" in str(info.value) and "horizon" in info.value.reason


def test_the_size_limits_hold_before_any_task_is_built():
    assert limits.SWEEP_TASKS < 200 * 200  # the case above is refused by the product alone
    big = {"from": 0, "to": 1, "num": limits.SWEEP_VALUES}
    with pytest.raises(TaskError, match="more than the limit"):
        sweep(vary={"horizon": big, "robot.friction.pendulum": big})


def test_a_sweep_file_resolves_its_task_relative_to_itself(tmp_path):
    s = load_sweep(os.path.join(DATA, "sweep_pr.yaml"))
    assert s.task_path == os.path.normpath(BASE) and len(s) == 12
    assert s.base_dir == EXAMPLES
    prints = validate(s)
    assert len(prints) == 12 and len(set(prints)) == 12  # every task a different problem


def test_bad_sweep_files_exit_2_and_write_nothing(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"task": BASE, "vary": {"horizon": [1.0, "abc"]}}))
    out = tmp_path / "out"
    assert main(["batch", str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "vary" in err and "abc" in err and "task 1" in err
    assert not out.exists()
    missing = tmp_path / "missing.yaml"
    missing.write_text(yaml.safe_dump({"task": "nowhere.yaml", "vary": {"horizon": [1.0]}}))
    assert main(["batch", str(missing), "-o", str(out)]) == 2
    assert "does not exist" in capsys.readouterr().err and not out.exists()
    assert main(["batch", str(bad), "-o", "/dev/null"]) == 2
    assert main(["batch", os.path.join(DATA, "sweep_pr.yaml"), "-o", "/dev/null"]) == 2
    assert "not a directory" in capsys.readouterr().err


def test_built_in_code():
    import uaplan

    s = uaplan.Sweep(yaml.safe_load(open(BASE)), EXAMPLES, ("horizon",), ((1.0, 1.2),))
    assert len(s) == 2 and s.chains() == [[0], [1]] and math.isclose(s.tasks()[1].data["horizon"], 1.2)
    with pytest.raises(TaskError, match="one of the varied keys"):
        s.replace(continuation="goal")
    assert isinstance(s, Sweep)


@pytest.mark.parametrize("name", sorted(n for n in os.listdir(os.path.join(EXAMPLES, "sweeps")) if n.endswith(".yaml")))
def test_shipped_sweeps_are_valid(name):
    s = load_sweep(os.path.join(EXAMPLES, "sweeps", name))
    assert len(validate(s)) == len(s) >= 10


def _table(statuses):
    from uaplan.manifest import Table, pending

    rows = []
    for i, status in enumerate(statuses):
        row = pending({"task": str(i), "horizon": repr(1.0 + 0.1 * i)})
        if status != "pending":
            row.update(status=status, success=str(status == "converged"), iterations=str(10 + i), time="0.5",
                       terminal_error="1e-08" if status == "converged" else "0.3", result=f"task-{i:04d}.npz",
                       start="cold")
        rows.append(row)
    return Table(["horizon"], rows)


def test_the_progress_bar_counts_done_failed_and_time_left():
    import io

    from uaplan.cli import BatchProgress

    stream = io.StringIO()
    progress = BatchProgress(20, stream)
    statuses = ["pending"] * 20
    for k, status in enumerate(["converged", "stalled"] + ["converged"] * 8):
        statuses[k] = status
        progress(_table(statuses), elapsed=2.0 * (k + 1))
    lines = stream.getvalue().splitlines()
    assert len(lines) == 10  # piped: a line every twentieth of the sweep, 20 tasks
    assert lines[-1].startswith("[" + "#" * 15 + "." * 15 + "] 10/20 tasks, 1 failed, 20 s")
    assert lines[-1].endswith("about 20 s left")  # 10 left at 2 s each


def test_the_summary_of_a_one_key_sweep_marks_failures_and_pending(tmp_path):
    from PIL import Image

    from uaplan.plots import plot_sweep

    s = sweep(vary={"horizon": [1.0 + 0.1 * i for i in range(6)]})
    path = plot_sweep(s, _table(["converged", "stalled", "converged", "converged", "pending", "pending"]),
                      str(tmp_path / "summary.png"))
    image = np.asarray(Image.open(path).convert("RGB"), int)
    assert image.shape[1] > 800
    red = (image[..., 0] > 200) & (image[..., 1] < 60) & (image[..., 2] < 60)
    assert red.sum() > 20  # the failed task's cross, in red
