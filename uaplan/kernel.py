"""Choice of the kernel that integrates the end-point map.

``python`` is the reference: the loop in :mod:`uaplan.end_point_map`.  ``compiled`` is the same
computation in C++ (``uaplan/_kernel.cpp``), built at install time when Pinocchio's headers are
available; the tests hold the two equal to rounding level.  ``auto`` takes the compiled kernel
when it was built.
"""

from __future__ import annotations

import weakref

import numpy as np

from .errors import UaplanError, shorten

try:
    from . import _kernel
except ImportError:  # built without the compiled kernel
    _kernel = None

KERNELS = ("auto", "python", "compiled")
_KINDS = {"revolute": 0, "prismatic": 1, "continuous": 2}


def compiled_available() -> bool:
    """Whether the compiled kernel was built."""
    return _kernel is not None


def _axis(joint_model) -> np.ndarray:
    """The joint axis: stored by the *Unaligned joints, the last letter of the others (RZ, PX, RUBY)."""
    concrete = joint_model.extract()
    if hasattr(concrete, "axis"):
        return np.array(concrete.axis, dtype=float)
    return np.array({"X": (1.0, 0, 0), "Y": (0, 1.0, 0), "Z": (0, 0, 1.0)}[joint_model.shortname()[-1]])


def compiled_kernel(robot):
    """The C++ kernel for ``robot``, or None where it is not built or the model has terms it
    does not reproduce (rotor inertia, armature)."""
    if _kernel is None:
        return None
    model = robot.model
    if np.any(np.asarray(model.armature) != 0) or np.any(np.asarray(model.rotorInertia) != 0):
        return None
    joints = range(1, model.njoints)
    placements = [np.array(model.jointPlacements[j].homogeneous) for j in joints]
    inertias = [model.inertias[j] for j in joints]
    return _kernel.Kernel(
        [_KINDS[j.kind] for j in robot.joints],
        np.array([_axis(model.joints[j]) for j in joints]),
        [int(model.parents[j]) for j in joints],
        placements,
        np.array([i.mass for i in inertias]),
        np.array([np.array(i.lever) for i in inertias]),
        [np.array(i.inertia) for i in inertias],
        np.array(model.gravity.linear),
        np.array(robot.damping),
        [int(i) for i in robot.idx_a],
        [int(i) for i in robot.idx_b],
        [int(i) for i in robot.pos_in_x],
        [int(i) for i in robot.vel_in_x],
        [j.idx_q for j in robot.joints],
    )


#: One compiled kernel per robot, shared by its end-point maps and re-simulations (its buffers
#: are scratch space: each call is self-contained).
_BUILT: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def select(robot, kernel: str):
    """The compiled kernel object for ``kernel`` = auto/compiled, or None for the Python one."""
    if kernel not in KERNELS:
        raise UaplanError(f"kernel must be one of {', '.join(KERNELS)}, got {shorten(kernel)}")
    if kernel == "python":
        return None
    if robot not in _BUILT:
        _BUILT[robot] = compiled_kernel(robot)
    compiled = _BUILT[robot]
    if compiled is None and kernel == "compiled":
        raise UaplanError("the compiled kernel is not available (not built, or the model has armature)")
    return compiled
