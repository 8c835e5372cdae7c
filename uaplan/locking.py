"""Locked joints: a URDF's joint held at a value, so that the robot a user brings plans without it.

A joint locked at q0 becomes a fixed joint whose origin carries the motion q0 gives it (a
rotation by q0 about its axis for a revolute or continuous joint, a translation by q0 along
it for a prismatic one): the child link sits where the joint at q0 puts it, and its inertia
joins the parent's. This is what Pinocchio's ``buildReducedModel`` does to a model; here it is
done to the URDF's text, so that both kernels (the compiled one parses the URDF itself), the
collision geometry and the playback (which place links by name) see the same reduced robot.
``tests/test_locking.py`` checks the result against ``buildReducedModel``.

A URDF ``<mimic>`` joint is planned as a joint of its own (the kernels have no coupled
joints): :func:`mimic_joints` lists them, so that ``uaplan check`` can say so and name the
lock that holds such a joint.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from typing import Mapping

import numpy as np

from . import limits
from .errors import ModelError
from .errors import listing, shorten, shown_path

#: The URDF joint types a lock applies to (the others have no single coordinate).
MOVABLE = ("revolute", "continuous", "prismatic")


def _rpy_matrix(rpy) -> np.ndarray:
    """The rotation of URDF's roll-pitch-yaw: Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF's roll-pitch-yaw of a rotation matrix (the inverse of :func:`_rpy_matrix`; at
    pitch +-pi/2 the roll takes all of the remaining rotation)."""
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:
        return math.atan2(-R[1, 2], R[1, 1]), pitch, 0.0
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


def _axis_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation by ``angle`` about the unit vector ``axis``."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def _numbers(element, key: str, default: str) -> np.ndarray:
    text = default if element is None else element.get(key, default)
    try:
        values = np.array([float(v) for v in text.split()], dtype=float)
    except ValueError:
        values = np.zeros(0)
    return values


def _joints(root) -> dict[str, ET.Element]:
    return {j.get("name"): j for j in root.iter("joint") if j.get("name") is not None and j.get("type") is not None}


def movable_joints(xml: str) -> list[str]:
    """The names of the URDF's revolute, continuous and prismatic joints, in document order."""
    return [name for name, j in _joints(ET.fromstring(xml)).items() if j.get("type") in MOVABLE]


def mimic_joints(xml: str) -> dict[str, str]:
    """Each ``<mimic>`` joint of the URDF and the joint it mimics."""
    out = {}
    for name, j in _joints(ET.fromstring(xml)).items():
        mimic = j.find("mimic")
        if mimic is not None and j.get("type") in MOVABLE:
            out[name] = str(mimic.get("joint"))
    return out


def locked_xml(xml: str, locked: Mapping[str, float], source: str = "<urdf>") -> str:
    """The URDF text ``xml`` with each joint of ``locked`` made a fixed joint at its value.

    Raises:
        ModelError: naming ``locked.<joint>`` where the joint is not a revolute, continuous or
            prismatic joint of the URDF, or its value is not finite or outside its URDF
            position limits, or where every movable joint would be locked.
    """
    try:
        root = ET.fromstring(xml)
    except ET.ParseError as e:
        raise ModelError(f"URDF {shown_path(source)} is not XML: {e}") from None
    joints = _joints(root)
    movable = [name for name, j in joints.items() if j.get("type") in MOVABLE]
    for name, value in locked.items():
        joint = joints.get(name)
        if joint is None or joint.get("type") not in MOVABLE:
            raise ModelError(f"{shown_path(source)}: joint {shorten(name)} to lock is not a revolute, continuous or "
                             f"prismatic joint of the URDF (joints: {listing(movable)})", f"locked.{name}", name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and abs(value) <= limits.ANGLE):
            raise ModelError.of(f"locked.{name}", value, f"must be a number in [-{limits.ANGLE:g}, {limits.ANGLE:g}]")
        limit = joint.find("limit")
        if joint.get("type") != "continuous" and limit is not None:
            lower, upper = float(limit.get("lower", "0")), float(limit.get("upper", "0"))
            if lower < upper and not lower <= value <= upper:
                raise ModelError.of(f"locked.{name}", value, f"must be inside joint {name}'s URDF limits "
                                    f"[{lower:g}, {upper:g}]")
    if movable and len(set(locked)) == len(movable):
        raise ModelError.of("locked", sorted(locked), "locks every movable joint: the robot would have none")
    for name, value in locked.items():
        joint = joints[name]
        origin = joint.find("origin")
        xyz, rpy = _numbers(origin, "xyz", "0 0 0"), _numbers(origin, "rpy", "0 0 0")
        axis = _numbers(joint.find("axis"), "xyz", "1 0 0")
        if xyz.shape != (3,) or rpy.shape != (3,) or axis.shape != (3,) or not np.linalg.norm(axis) > 0:
            raise ModelError.of(f"locked.{name}", value, f"joint {name}'s origin or axis in the URDF is not three "
                                "numbers")
        axis = axis / np.linalg.norm(axis)
        R = _rpy_matrix(rpy)
        if joint.get("type") == "prismatic":
            xyz = xyz + R @ (float(value) * axis)
        else:
            R = R @ _axis_rotation(axis, float(value))
        if origin is None:
            origin = ET.SubElement(joint, "origin")
        origin.set("xyz", " ".join(repr(float(v)) for v in xyz))
        origin.set("rpy", " ".join(repr(float(v)) for v in _matrix_rpy(R)))
        joint.set("type", "fixed")
        for child in [c for c in joint if c.tag in ("axis", "limit", "dynamics", "mimic", "safety_controller",
                                                     "calibration")]:
            joint.remove(child)
    for joint in joints.values():  # a joint that mimicked a locked one is a joint of its own now
        mimic = joint.find("mimic")
        if mimic is not None and mimic.get("joint") in locked:
            joint.remove(mimic)
    return ET.tostring(root, encoding="unicode")
