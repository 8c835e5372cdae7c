"""Choice of the kernel that integrates the end-point map.

``python`` is the reference: the loop in :mod:`uaplan.end_point_map`.  ``compiled`` is the same
computation in C++ (``uaplan/cpp/``, one file per concept), built at install time when Pinocchio's headers are
available; the tests hold the two equal to rounding level.  ``auto`` takes the compiled kernel
when it was built and supports the problem; ``compiled`` refuses a problem it does not support.

The codes that cross the boundary (joint, constraint, cost and basis kinds) are defined once, in
the C++ module, which exports them by name (``JOINT_KINDS``, ``BOUND_KINDS``, ``COST_KINDS``,
``BASIS_KINDS``); this module maps uaplan's names through them and checks at import that the
kernel exports them (a kernel built from older sources is not used).  A member whose kind the
kernel lacks is run by the Python kernel (or, in the re-simulation, by scipy); the C++ side
raises on an unknown code.
Before a compiled kernel is used for a robot, its dynamics are spot-checked at states spread
over the state space (and the compiled re-simulation's at states of its motion): x' = f(x) + G(x)
u by the CRBA, RNEA and Schur solve it plans with must equal x' by Pinocchio's articulated-body
algorithm (ABA) fed the torques (3) it implies, to ``SPOT_TOLERANCE``.  The check runs in the
kernel: importing Pinocchio's Python bindings for a reference would cost a plain solve about
0.09 s (tests/test_kernel.py holds the compiled dynamics equal to the Python model's).

The module loads without Pinocchio's Python bindings: the kernel links ``libpinocchio_default``
and ``libpinocchio_parsers`` of the pin wheel, found through its run path beside the installed
package or, for a checkout, loaded here from the wheel's folder (:func:`_load_libraries`).
"""

from __future__ import annotations

import weakref

import numpy as np

from .errors import UaplanError, shorten

#: The pin wheel's libraries the kernel links to.
LIBRARIES = ("libpinocchio_default.so", "libpinocchio_parsers.so")


def _load_libraries() -> bool:
    """Load the pin wheel's libraries (``LIBRARIES``) globally, from the folder that holds them
    above the ``pinocchio`` package, without importing it (a kernel built in a checkout has
    its build environment's folder in its run path); whether any was loaded."""
    import ctypes
    import importlib.util
    import os

    spec = importlib.util.find_spec("pinocchio")
    folder = os.path.dirname(spec.origin) if spec is not None and spec.origin else ""
    for _ in range(6):
        folder = os.path.dirname(folder)
        if os.path.exists(os.path.join(folder, "lib", LIBRARIES[0])):
            break
    else:
        return False
    loaded = False
    for name in LIBRARIES:
        path = os.path.join(folder, "lib", name)
        if os.path.exists(path):
            ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
            loaded = True
    return loaded


_import_error = ""
try:
    try:
        from . import _kernel  # type: ignore[attr-defined,unused-ignore]  # the compiled module has no stubs
    except ImportError as e:
        if "libpinocchio" not in str(e) or not _load_libraries():
            raise
        from . import _kernel  # type: ignore[attr-defined,unused-ignore]
except (ImportError, OSError) as e:  # built without the compiled kernel, or it does not load
    _kernel = None
    _import_error = str(e)

KERNELS = ("auto", "python", "compiled")
#: The joint and bound kind names uaplan uses, which the kernel must export codes for.
JOINT_KIND_NAMES = ("revolute", "prismatic", "continuous")
#: The version of the kernel's interface this uaplan calls (2: the free horizon's column in
#: ``integrate``; 3: ``read_urdf``, ``articulated_derivative`` and ``mass_matrix``).
ABI = 3


def _codes_match() -> bool:
    """Whether the built kernel exports a code for every joint kind uaplan has, and the tables of
    the bound, cost and basis kinds it integrates."""
    try:
        return (getattr(_kernel, "ABI", 1) == ABI and set(JOINT_KIND_NAMES) <= set(_kernel.JOINT_KINDS)
                and all(isinstance(table, dict) for table in (_kernel.BOUND_KINDS, _kernel.COST_KINDS,
                                                              _kernel.BASIS_KINDS)))
    except AttributeError:  # a kernel built from older sources
        return False


if _kernel is not None and not _codes_match():
    import warnings

    warnings.warn("uaplan: the compiled kernel does not match this uaplan's sources (reinstall uaplan); "
                  "the Python kernel runs instead", RuntimeWarning, stacklevel=2)
    _kernel = None


def bound_codes(constraints) -> tuple[list[int], list[int]] | None:
    """(the kernel's kind codes, indices) of ``constraints``, or None where one is not supported."""
    specs = [c.compiled_spec() for c in constraints]
    if _kernel is None or any(spec is None or spec[0] not in _kernel.BOUND_KINDS for spec in specs):
        return None
    return [int(_kernel.BOUND_KINDS[kind]) for kind, _ in specs], [int(index) for _, index in specs]


def cost_codes(costs) -> tuple[list[int], list[np.ndarray]] | None:
    """(the kernel's kind codes, weights) of running ``costs``, or None where one is not supported
    (empty weights: all 1)."""
    specs = [c.compiled_spec() for c in costs]
    if _kernel is None or any(spec is None or spec[0] not in _kernel.COST_KINDS for spec in specs):
        return None
    return ([int(_kernel.COST_KINDS[kind]) for kind, _ in specs],
            [np.asarray(weights if weights is not None else [], float) for _, weights in specs])


def basis_code(basis) -> tuple[int, list[float]] | None:
    """(the kernel's code, parameters) of a control basis, or None where the kernel lacks it."""
    spec = basis.compiled_spec()
    if _kernel is None or spec is None or spec[0] not in _kernel.BASIS_KINDS:
        return None
    return int(_kernel.BASIS_KINDS[spec[0]]), list(spec[1])


def build_record() -> dict | None:
    """What the install's kernel build recorded (setup.py writes ``_kernel_build.json``: outcome
    built, failed or skipped, the reason, its seconds and date), or None without a record."""
    import json
    import os

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_kernel_build.json")
    try:
        with open(path) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def describe() -> str:
    """One line: the kernel ``auto`` runs and, from the build record, why."""
    record = build_record() or {}
    built = (f"built in {record['seconds']:g} s on {record.get('date', '?')}"
             if record.get("outcome") == "built" and isinstance(record.get("seconds"), (int, float)) else "")
    if _kernel is not None:
        reader = "" if urdf_reader() is not None else \
            "; without its URDF reader, which needs Pinocchio >= 4: the Python bindings parse URDFs"
        return "compiled (uaplan._kernel" + (f", {built}" if built else "") + reader + ")"
    reason = {"failed": f"its build failed: {str(record.get('reason', ''))[:300]}",
              "skipped": "its build was skipped (UAPLAN_NO_KERNEL)",
              "built": f"it was built ({built}) but does not load or does not match these sources"
                       + (f" ({_import_error[:200]})" if _import_error else "")}.get(
        str(record.get("outcome")), "it is not installed (no build record)")
    return f"python: the compiled kernel is not used, {reason}; plans run 5-20x slower (reinstall uaplan)"


_warned = False


def warn_once(stream) -> None:
    """Write the Python-fallback line to ``stream`` the first time it is asked, when the compiled
    kernel is not there (``uaplan solve`` and ``check`` ask before planning)."""
    global _warned
    if _kernel is None and not _warned:
        _warned = True
        stream.write(f"uaplan: warning: kernel {describe()}\n")


def compiled_available() -> bool:
    """Whether the compiled kernel was built."""
    return _kernel is not None


def urdf_reader():
    """The compiled kernel's URDF reader (``read_urdf(xml) -> dict`` of BodyTree's fields), or
    None where the kernel is not built or was built without it."""
    if _kernel is None or not getattr(_kernel, "HAS_URDF_READER", False):
        return None
    return _kernel.read_urdf


def compiled_kernel(robot):
    """The C++ kernel for ``robot``, or None where it is not built or the model has terms it
    does not reproduce (rotor inertia, armature)."""
    if _kernel is None:
        return None
    tree = robot.tree
    if np.any(tree.armature != 0) or np.any(tree.rotor_inertia != 0):
        return None
    if any(j.kind not in _kernel.JOINT_KINDS for j in robot.joints):
        return None
    return _kernel.Kernel(
        [int(_kernel.JOINT_KINDS[j.kind]) for j in robot.joints],
        np.array(tree.axes),
        list(tree.parents),
        list(tree.placements),
        np.array(tree.masses),
        np.array(tree.levers),
        list(tree.rotational_inertias),
        np.array(tree.gravity),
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


#: Seeded random states and controls at which a compiled kernel's dynamics must match the Python
#: model's before it is used, and the relative agreement asked for.
SPOT_CHECKS = 4
SPOT_TOLERANCE = 1e-9


def agrees(compiled, states, controls) -> bool:
    """Whether the compiled dynamics equal, to ``SPOT_TOLERANCE`` at the given states and
    controls, the accelerations Pinocchio's ABA gives for the torques (3) they imply (the
    module's notes)."""
    for x, u in zip(states, controls):
        reference = np.asarray(compiled.articulated_derivative(x, u))
        if not np.all(np.abs(np.asarray(compiled.derivative(x, u)) - reference)
                      <= SPOT_TOLERANCE * (1.0 + np.abs(reference))):
            return False
    return True


def spread(rows: int, columns: int) -> np.ndarray:
    """``rows`` points spread over [-1, 1]^columns, the same on every call: a Weyl sequence,
    frac(k sqrt(p_j)) over the primes p_j, so that no two coordinates move together (and
    numpy.random, 27 ms of import, is not needed for it)."""
    primes = [p for p in range(2, 8 * columns + 8) if all(p % d for d in range(2, int(p ** 0.5) + 1))][:columns]
    k = np.arange(1, rows + 1)[:, None]
    return 2.0 * np.mod(k * np.sqrt(np.array(primes, float))[None, :], 1.0) - 1.0


def spot_check(compiled, robot) -> bool:
    """Whether the compiled dynamics agree with Pinocchio's ABA (:func:`agrees`) at a few
    states and controls spread over [-1, 1] (:func:`spread`)."""
    points = spread(SPOT_CHECKS, robot.state_dim + robot.m)
    states, controls = points[:, :robot.state_dim], points[:, robot.state_dim:]
    return agrees(compiled, states, controls)


def select(robot, kernel: str):
    """The compiled kernel object for ``kernel`` = auto/compiled, or None for the Python one."""
    if kernel not in KERNELS:
        raise UaplanError(f"kernel must be one of {', '.join(KERNELS)}, got {shorten(kernel)}")
    if kernel == "python":
        return None
    if robot not in _BUILT:
        compiled = compiled_kernel(robot)
        _BUILT[robot] = compiled if compiled is not None and spot_check(compiled, robot) else None
    compiled = _BUILT[robot]
    if compiled is None and kernel == "compiled":
        raise UaplanError("the compiled kernel is not available for this robot (not built, a joint kind or "
                          "armature it lacks, or dynamics that fail their check against Pinocchio's ABA)")
    return compiled
