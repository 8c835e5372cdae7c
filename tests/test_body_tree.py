"""The body tree the compiled kernel reads from a URDF equals the one read from Pinocchio's Python
model of the same file, and a robot built on it plans without importing Pinocchio's bindings
until Python code asks for ``robot.model``."""

import os
import subprocess
import sys

import numpy as np
import pytest

from uaplan import ModelError, Robot
from uaplan.body_tree import FIELDS, BodyTree
from uaplan.kernel import urdf_reader
from uaplan.robot import read_urdf, resolve_urdf
from conftest import EXAMPLES, URDF

if urdf_reader() is None:
    if os.environ.get("UAPLAN_REQUIRE_KERNEL"):
        pytest.fail("the compiled kernel with its URDF reader is required (UAPLAN_REQUIRE_KERNEL)", pytrace=False)
    pytest.skip("compiled kernel (with its URDF reader) not built", allow_module_level=True)

#: Every robot of the shipped examples and tests.
URDFS = [os.path.join(URDF, name) for name in ("pr.urdf", "rr.urdf", "rrr.urdf")] + [
    "example-robot-data:double_pendulum", "example-robot-data:double_pendulum_continuous", "example-robot-data:ur5"]


def _python_tree(urdf: str) -> BodyTree:
    import pinocchio as pin

    return BodyTree.from_model(pin.buildModelFromUrdf(resolve_urdf(urdf)))


@pytest.mark.parametrize("urdf", URDFS, ids=os.path.basename)
def test_the_kernels_tree_equals_the_python_models_field_by_field(urdf):
    compiled, python = BodyTree.from_xml(read_urdf(urdf)), _python_tree(urdf)
    assert compiled.same_as(python)
    assert not compiled.same_as(BodyTree.from_fields({**{n: getattr(python, n) for n in FIELDS},
                                                      "masses": python.masses * 1.001}))


def test_a_robot_read_by_the_kernel_builds_the_same_pinocchio_model_when_asked():
    import pinocchio as pin

    path = os.path.join(URDF, "rr.urdf")
    options = dict(friction={"elbow": 0.3}, gravity=[0.0, -9.81, 0.0], mass_scale={"elbow": 1.2})
    robot = Robot.from_urdf(path, ["elbow"], **options)
    assert robot._model is None  # not built yet
    reference = Robot(pin.buildModelFromUrdf(path), ["elbow"], source=path, **options)
    assert robot.tree.same_as(reference.tree)
    with pytest.raises(ValueError, match="read-only"):
        robot.tree.masses[0] = 2.0
    model = robot.model
    np.testing.assert_array_equal(model.damping, reference.model.damping)
    np.testing.assert_array_equal(model.gravity.linear, reference.model.gravity.linear)
    for j in range(1, model.njoints):
        assert model.inertias[j].isApprox(reference.model.inertias[j], 1e-15)
    x = np.array([0.3, -0.2, 0.7, 0.1])
    np.testing.assert_allclose(robot.mass_matrix(x), reference.mass_matrix(x), rtol=1e-14)


def test_a_urdf_pinocchio_cannot_parse_is_refused_naming_the_file(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/>"
                   "<child link='missing'/></joint></robot>")
    with pytest.raises(ModelError, match="bad.urdf could not be parsed by Pinocchio"):
        Robot.from_urdf(str(bad), ["j"])


def test_a_plain_solve_never_imports_pinocchios_bindings(tmp_path):
    task = os.path.join(EXAMPLES, "rr_friction.yaml")
    code = (f"import sys\nfrom uaplan.cli import main\n"
            f"assert main(['solve', {task!r}, '-o', 'r.npz', '--quiet']) == 0\n"
            f"print(sorted(m for m in sys.modules if m.split('.')[0] in ('pinocchio', 'coal', 'eigenpy')))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path), timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip().splitlines()[-1] == "[]"
