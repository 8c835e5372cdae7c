"""Locked joints (robot.locked, uaplan/locking.py): the URDF rewritten with fixed joints gives
Pinocchio's own reduced model (buildReducedModel of the full model at the locked values), the
geometry sits where the full robot's does, a task plans with a joint locked and verifies, and
every wrong lock is refused with its key and value."""

import os

import numpy as np
import pinocchio as pin
import pytest
import yaml

from conftest import EXAMPLES, URDF
import uaplan
from uaplan.cli import main
from uaplan.errors import ModelError
from uaplan.locking import locked_xml, mimic_joints
from uaplan.robot import Robot, read_urdf

#: A revolute joint mid-chain, a prismatic finger, on example-robot-data's Panda.
PANDA_LOCKS = {"panda_joint3": 0.7, "panda_finger_joint1": 0.02}


def reference(xml, locks):
    """Pinocchio's reduced model of the full URDF model at the locked values."""
    full = pin.buildModelFromXML(xml)
    q = pin.neutral(full)
    for name, value in locks.items():
        q[full.joints[full.getJointId(name)].idx_q] = value
    return full, pin.buildReducedModel(full, [full.getJointId(n) for n in locks], q), q


@pytest.mark.parametrize("urdf,locks", [("example-robot-data:panda", PANDA_LOCKS),
                                        ("example-robot-data:ur5", {"elbow_joint": -1.1, "wrist_3_joint": 2.5}),
                                        (os.path.join(URDF, "rrr.urdf"), {"elbow": 0.4})])
def test_the_locked_urdf_is_pinocchios_reduced_model(urdf, locks):
    xml = read_urdf(urdf)
    _, expected, _ = reference(xml, locks)
    ours = pin.buildModelFromXML(locked_xml(xml, locks))
    assert list(ours.names) == list(expected.names)
    rng = np.random.default_rng(3)
    d, e = ours.createData(), expected.createData()
    for _ in range(4):
        q, v = pin.randomConfiguration(expected), rng.standard_normal(expected.nv)
        np.testing.assert_allclose(np.triu(pin.crba(ours, d, q)), np.triu(pin.crba(expected, e, q)), atol=1e-12)
        zero = np.zeros(expected.nv)
        np.testing.assert_allclose(pin.rnea(ours, d, q, v, zero), pin.rnea(expected, e, q, v, zero), atol=1e-11)
        pin.framesForwardKinematics(ours, d, q)
        pin.framesForwardKinematics(expected, e, q)
        for frame in expected.frames:
            if ours.existFrame(frame.name):
                np.testing.assert_allclose(d.oMf[ours.getFrameId(frame.name)].homogeneous,
                                           e.oMf[expected.getFrameId(frame.name)].homogeneous, atol=1e-12)


def test_the_geometry_of_a_locked_robot_sits_where_the_full_robots_does():
    from uaplan.playback import geometry_models

    robot = Robot.from_urdf("example-robot-data:panda", ["panda_joint7"], locked=PANDA_LOCKS)
    full, _, q_full = reference(read_urdf("example-robot-data:panda"), PANDA_LOCKS)
    q = np.array([q_full[full.joints[full.getJointId(n)].idx_q] for n in robot.joint_names])
    _, visual = geometry_models("example-robot-data:panda", robot.model)
    _, full_visual = geometry_models("example-robot-data:panda")
    ours, theirs = pin.GeometryData(visual), pin.GeometryData(full_visual)
    pin.updateGeometryPlacements(robot.model, robot.model.createData(), visual, ours, q)
    pin.updateGeometryPlacements(full, full.createData(), full_visual, theirs, q_full)
    assert len(visual.geometryObjects) == len(full_visual.geometryObjects) > 0
    for i, g in enumerate(visual.geometryObjects):
        j = full_visual.getGeometryId(g.name)
        np.testing.assert_allclose(ours.oMg[i].homogeneous, theirs.oMg[j].homogeneous, atol=1e-12)


def locked_task(tmp_path, **robot):
    """examples/ur5_passive_wrist.yaml with wrist_3_joint locked at 0.4 (left out of start and
    goal): five joints, one passive; ``robot`` keys replace the task's."""
    data = yaml.safe_load(open(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml")))
    data["robot"]["locked"] = {"wrist_3_joint": 0.4}
    data["robot"].update(robot)
    for section in ("start", "goal"):
        del data[section]["wrist_3_joint"]
    path = tmp_path / "locked.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_task_with_a_locked_joint_plans_and_verifies(tmp_path, capsys):
    path = locked_task(tmp_path)
    task = uaplan.load_task(str(path))
    assert task.problem.robot.joint_names == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                              "wrist_1_joint", "wrist_2_joint"]
    result = uaplan.plan(task.problem)
    assert result.success
    assert main(["check", str(path)]) == 0
    assert "wrist_3_joint    locked at 0.4" in capsys.readouterr().out


@pytest.mark.parametrize("robot,key,value", [
    ({"locked": {"wrist_9_joint": 0.0}}, "robot.locked.wrist_9_joint", "wrist_9_joint"),
    ({"locked": {"wrist_3_joint": 9.0}}, "robot.locked.wrist_3_joint", "9.0"),  # URDF limits +-2 pi
    ({"locked": {"wrist_3_joint": "nan"}}, "robot.locked.wrist_3_joint", "nan"),
    ({"locked": {"wrist_1_joint": 0.1, "wrist_3_joint": 0.4}}, "robot.locked.wrist_1_joint", "0.1"),  # passive
    ({"locked": [0.4]}, "robot.locked", "[0.4]"),
])
def test_a_wrong_lock_is_refused_with_its_key_and_value(tmp_path, capsys, robot, key, value):
    path = locked_task(tmp_path, **robot)
    out = tmp_path / "r.npz"
    assert main(["solve", str(path), "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert key in err and value in err
    assert not out.exists()


def test_locking_every_movable_joint_is_refused():
    xml = read_urdf(os.path.join(URDF, "rr.urdf"))
    with pytest.raises(ModelError, match="locks every movable joint"):
        locked_xml(xml, {"shoulder": 0.0, "elbow": 0.0})


def test_mimic_joints_are_named_and_a_lock_of_the_leader_frees_the_follower():
    xml = read_urdf("example-robot-data:panda")
    assert mimic_joints(xml) == {"panda_finger_joint2": "panda_finger_joint1"}
    assert mimic_joints(locked_xml(xml, {"panda_finger_joint1": 0.01})) == {}
    robot = Robot.from_urdf("example-robot-data:panda", ["panda_joint7"])
    assert robot.mimic_joints == {"panda_finger_joint2": "panda_finger_joint1"}
