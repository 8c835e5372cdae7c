"""The example scripts run as documented."""

import os
import runpy

from conftest import EXAMPLES


def test_rr_from_code_example_plans_and_plots(tmp_path):
    module = runpy.run_path(os.path.join(EXAMPLES, "rr_from_code.py"))
    assert module["main"](str(tmp_path)) == 0
    assert len(os.listdir(tmp_path)) == 5


def test_every_example_is_listed():
    listed = open(os.path.join(EXAMPLES, "README.md")).read()
    for name in os.listdir(EXAMPLES):
        if name.endswith((".py", ".yaml")):
            assert f"`{name}`" in listed, name
