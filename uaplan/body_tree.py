"""The robot's kinematic tree and inertias as plain arrays: what uaplan reads of a Pinocchio model.

A :class:`BodyTree` holds, joint by joint, the names, kinds, coordinates, parents, placements,
inertias and axes, the joints' damping, armature and limits, gravity, and the frames.  It is read
either from a ``pinocchio.Model`` (:meth:`BodyTree.from_model`) or from a URDF document by
Pinocchio's own URDF parser run inside the compiled kernel (:meth:`BodyTree.from_xml`, the twin
of ``cpp/body_tree.cpp``): the same parser, so the same model, without importing Pinocchio's
Python bindings, about 0.09 s of a 0.3 s ``uaplan solve`` process.  :class:`~uaplan.robot.Robot`
plans on the tree and builds the Pinocchio model itself only where Python code asks for it (the
Python kernel, frame goals, obstacles, playback, identification).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np

@dataclass(frozen=True, eq=False)
class BodyTree:
    """A Pinocchio model's joints (the universe left out), frames and gravity, as arrays.

    Per joint j (model order): ``names``, ``shortnames`` (Pinocchio's joint type, such as
    ``JointModelRZ``), ``nq``, ``nv``, ``idx_q``, ``idx_v``, ``parents`` (0 is the universe),
    ``placements`` (J, 4, 4) in the parent joint's frame, the inertia of the body it moves
    (``masses`` (J,), ``levers`` (J, 3), ``rotational_inertias`` (J, 3, 3)) and ``axes`` (J, 3).
    Per coordinate: ``lower``/``upper`` (nq,), ``velocity``/``effort``/``damping``/``armature``/
    ``rotor_inertia`` (nv,).  ``gravity`` (3,), and per frame ``frame_names``, ``frame_types``,
    ``frame_parents`` (the joint it is attached to) and ``frame_placements`` (F, 4, 4).
    """

    names: tuple[str, ...]
    shortnames: tuple[str, ...]
    nq: tuple[int, ...]
    nv: tuple[int, ...]
    idx_q: tuple[int, ...]
    idx_v: tuple[int, ...]
    parents: tuple[int, ...]
    placements: np.ndarray
    masses: np.ndarray
    levers: np.ndarray
    rotational_inertias: np.ndarray
    axes: np.ndarray
    damping: np.ndarray
    armature: np.ndarray
    rotor_inertia: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray
    gravity: np.ndarray
    frame_names: tuple[str, ...]
    frame_types: tuple[str, ...]
    frame_parents: tuple[int, ...]
    frame_placements: np.ndarray

    def __post_init__(self):
        for name in FIELDS:  # frozen, its arrays too (a robot replaces them, never edits them)
            value = getattr(self, name)
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    @classmethod
    def from_fields(cls, fields: dict[str, Any]) -> "BodyTree":
        """A tree from its fields (the kernel's ``read_urdf`` dictionary), as arrays and tuples."""
        values: dict[str, Any] = {}
        for name in FIELDS:
            value = fields[name]
            if name in ("names", "shortnames", "frame_names", "frame_types"):
                values[name] = tuple(str(v) for v in value)
            elif name in ("nq", "nv", "idx_q", "idx_v", "parents", "frame_parents"):
                values[name] = tuple(int(v) for v in value)
            else:
                shape = {"placements": (-1, 4, 4), "frame_placements": (-1, 4, 4), "levers": (-1, 3),
                         "rotational_inertias": (-1, 3, 3), "axes": (-1, 3)}.get(name)
                array = np.array(value, dtype=float)
                values[name] = array.reshape(shape) if shape is not None else array.ravel()
        return cls(**values)

    @classmethod
    def from_model(cls, model) -> "BodyTree":
        """The tree of a ``pinocchio.Model`` (its joints' axes as the kernel reads them)."""
        joints = range(1, model.njoints)
        inertias = [model.inertias[j] for j in joints]
        frames = list(model.frames)
        return cls.from_fields({
            "names": [model.names[j] for j in joints],
            "shortnames": [model.joints[j].shortname() for j in joints],
            "nq": [model.joints[j].nq for j in joints], "nv": [model.joints[j].nv for j in joints],
            "idx_q": [model.joints[j].idx_q for j in joints], "idx_v": [model.joints[j].idx_v for j in joints],
            "parents": [model.parents[j] for j in joints],
            "placements": [np.array(model.jointPlacements[j].homogeneous) for j in joints],
            "masses": [i.mass for i in inertias], "levers": [np.array(i.lever) for i in inertias],
            "rotational_inertias": [np.array(i.inertia) for i in inertias],
            "axes": [joint_axis(model.joints[j]) for j in joints],
            "damping": model.damping, "armature": model.armature, "rotor_inertia": model.rotorInertia,
            "lower": model.lowerPositionLimit, "upper": model.upperPositionLimit,
            "velocity": model.velocityLimit, "effort": model.effortLimit, "gravity": model.gravity.linear,
            "frame_names": [f.name for f in frames], "frame_types": [str(f.type).rsplit(".", 1)[-1] for f in frames],
            "frame_parents": [f.parentJoint for f in frames],
            "frame_placements": [np.array(f.placement.homogeneous) for f in frames],
        })

    @classmethod
    def from_xml(cls, xml: str) -> "BodyTree | None":
        """The tree of a URDF document by Pinocchio's parser in the compiled kernel, or None
        where the kernel is not built or has no URDF reader.  A document Pinocchio cannot parse
        raises ValueError (urdfdom prints its reasons on standard error)."""
        from .kernel import urdf_reader

        reader = urdf_reader()
        if reader is None:
            return None
        return cls.from_fields(reader(xml))

    def same_as(self, other: "BodyTree") -> bool:
        """Whether ``other`` has every field equal to this tree's (NaN equal to NaN)."""
        for name in FIELDS:
            a, b = getattr(self, name), getattr(other, name)
            if not (a == b if isinstance(a, tuple) else a.shape == b.shape and np.array_equal(a, b, equal_nan=True)):
                return False
        return True

    @property
    def njoints(self) -> int:
        """The number of joints (the universe not counted)."""
        return len(self.names)

    @property
    def nv_total(self) -> int:
        return int(sum(self.nv))

    @property
    def nq_total(self) -> int:
        return int(sum(self.nq))


#: The fields of a tree, in the order of the kernel's ``read_urdf`` dictionary.
FIELDS = tuple(f.name for f in fields(BodyTree))


def joint_axis(joint_model) -> np.ndarray:
    """The axis of a one-degree-of-freedom Pinocchio joint: stored by the *Unaligned joints, the
    last letter of the others' names (RZ, PX, RUBY); zeros for any other joint."""
    concrete = joint_model.extract()
    if hasattr(concrete, "axis"):
        return np.array(concrete.axis, dtype=float)
    if joint_model.nv != 1:
        return np.zeros(3)
    return np.array({"X": (1.0, 0, 0), "Y": (0, 1.0, 0), "Z": (0, 0, 1.0)}.get(joint_model.shortname()[-1], (0, 0, 0)),
                    dtype=float)
