"""README's Python blocks run as written, each as a script in a fresh directory that holds the
checkout's examples/ and urdf/ (its paths are relative to the checkout)."""

import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

pytestmark = pytest.mark.slow


def python_blocks():
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        return re.findall(r"```python\n(.*?)```", f.read(), re.S)


@pytest.mark.parametrize("index", range(len(python_blocks())))
def test_a_python_block_of_the_readme_runs_as_written(index, tmp_path):
    for name in ("examples", "urdf"):
        os.symlink(os.path.join(ROOT, name), tmp_path / name)
    script = tmp_path / "block.py"
    script.write_text(python_blocks()[index])
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "Traceback" not in run.stderr
