"""The kernel build is visible: it records its outcome, a required kernel fails the build, and
``uaplan check`` and ``uaplan solve`` name the kernel they run (warning once on the fallback)."""

import io
import json
import os
import subprocess
import sys

import pytest
from conftest import EXAMPLES, ROOT

from uaplan import kernel


def _build(tmp_path, **env):
    """setup.py build_ext into tmp_path with a compiler that always fails (no compiling happens;
    where the test environment lacks the build's headers, it fails before that)."""
    environment = {**os.environ, "CC": "false", "CXX": "false", "LDSHARED": "false", **env}
    environment.pop("UAPLAN_NO_KERNEL", None)
    run = subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--build-lib", str(tmp_path / "lib"),
                          "--build-temp", str(tmp_path / "tmp")], cwd=ROOT, env=environment, capture_output=True,
                         text=True, timeout=300)
    record = tmp_path / "lib" / "uaplan" / "_kernel_build.json"
    return run, (json.loads(record.read_text()) if record.exists() else None)


def test_a_failed_build_is_recorded_and_the_install_goes_on(tmp_path):
    run, record = _build(tmp_path, UAPLAN_REQUIRE_KERNEL="")
    assert run.returncode == 0, run.stderr
    # the compiler fails, or (without cmeel-eigen's headers in the test environment) no build starts
    assert record["outcome"] == "failed"
    assert "CompileError" in record["reason"] or "headers or pybind11 not found" in record["reason"]
    assert "could not be built" in run.stderr


def test_a_required_kernel_that_does_not_build_fails_the_build(tmp_path):
    run, record = _build(tmp_path, UAPLAN_REQUIRE_KERNEL="1")
    assert run.returncode != 0
    assert "UAPLAN_REQUIRE_KERNEL" in run.stderr and record["outcome"] == "failed"


def test_the_fallback_is_named_with_the_builds_reason_and_warned_once(monkeypatch):
    monkeypatch.setattr(kernel, "_kernel", None)
    monkeypatch.setattr(kernel, "_warned", False)
    monkeypatch.setattr(kernel, "build_record", lambda: {"outcome": "failed", "reason": "CompileError: no g++"})
    line = kernel.describe()
    assert line.startswith("python") and "its build failed: CompileError: no g++" in line
    stream = io.StringIO()
    kernel.warn_once(stream)
    kernel.warn_once(stream)
    assert stream.getvalue().count("warning") == 1
    monkeypatch.setattr(kernel, "build_record", lambda: None)
    assert "not installed" in kernel.describe()


@pytest.mark.skipif(not kernel.compiled_available(), reason="the compiled kernel is not built")
def test_check_names_the_compiled_kernel(capsys):
    import uaplan.cli

    assert uaplan.cli.main(["check", os.path.join(EXAMPLES, "pr_friction.yaml")]) == 0
    captured = capsys.readouterr()
    assert "kernel: compiled (uaplan._kernel" in captured.out and "warning" not in captured.err
