"""The robot: a Pinocchio model split into active and passive joints.

A URDF (a file path, or ``example-robot-data:NAME``) is loaded into Pinocchio.  Every joint must
have one degree of freedom: revolute, prismatic, or continuous (Pinocchio stores a continuous
joint as (cos, sin), nq = 2; the planning state uses its unwrapped angle).  The joints named
``passive`` have no actuator; the others are active.

The planning state is ``x = (q_a, dq_a, q_b, dq_b)`` (Sec. 2.1): active positions, active
velocities, passive positions, passive velocities, each group in model order.

A robot plans on its :class:`~uaplan.body_tree.BodyTree`, read from the URDF by Pinocchio's parser
inside the compiled kernel where it is built; the ``pinocchio.Model`` itself (``robot.model``) is
built on first use, by Pinocchio's Python bindings from the same document, so that a plain solve
does not import them.
"""

from __future__ import annotations

import contextlib
import os
import stat
import sys
import tempfile
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np
import numpy.typing as npt

from . import limits
from .body_tree import BodyTree
from .errors import ModelError, listing, shorten, shorten_text, shown_path

if TYPE_CHECKING:
    import pinocchio as pin

EXAMPLE_ROBOT_DATA_PREFIX = "example-robot-data:"


@dataclass(frozen=True)
class Joint:
    """One planning joint.

    Attributes:
        name: Joint name in the URDF.
        kind: ``"revolute"``, ``"prismatic"`` or ``"continuous"``.
        idx_q: Index of its first coordinate in Pinocchio's q.
        idx_v: Index of its velocity in Pinocchio's v (and of its row in M, N).
        passive: True when the joint has no actuator.
    """

    name: str
    kind: str
    idx_q: int
    idx_v: int
    passive: bool


def _joint_kind(name: str, nq: int, nv: int) -> str | None:
    """The planning kind of a Pinocchio joint type ``name`` (its shortname) with nq, nv."""
    if nv != 1:
        return None
    if nq == 2 and ("RUB" in name or "RevoluteUnbounded" in name):
        return "continuous"
    if nq == 1 and (name.startswith("JointModelR") or "Revolute" in name):
        return "revolute"
    if nq == 1 and (name.startswith("JointModelP") or "Prismatic" in name):
        return "prismatic"
    return None


def resolve_urdf(urdf: str) -> str:
    """The path of a URDF given as a file path or as ``example-robot-data:NAME``."""
    if urdf.startswith(EXAMPLE_ROBOT_DATA_PREFIX):
        name = urdf[len(EXAMPLE_ROBOT_DATA_PREFIX):]
        try:
            import example_robot_data
        except ImportError as e:  # pragma: no cover - it is a dependency
            raise ModelError(
                f"{shown_path(urdf)} needs the 'example_robot_data' loader: "
                "pip install example-robot-data-loaders"
            ) from e
        try:
            loader = example_robot_data.robots_loader.ROBOTS[name]
        except KeyError:
            known = ", ".join(sorted(example_robot_data.robots_loader.ROBOTS))
            raise ModelError(
                f"example-robot-data has no robot {shorten(name)} (robots: {known})"
            ) from None
        try:
            return loader().df_path
        except Exception as e:
            raise ModelError(f"example-robot-data could not load {shorten(name)}: {e}") from e
    try:
        info = os.stat(urdf)
    except FileNotFoundError:
        raise ModelError(f"URDF file {shown_path(urdf)} does not exist") from None
    except OSError as e:
        raise ModelError(f"URDF file {shown_path(urdf)} cannot be read: {e.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else "not a regular file"
        raise ModelError(f"URDF {shown_path(urdf)} is {kind}")
    if info.st_size > limits.URDF_FILE_BYTES:
        raise ModelError(f"URDF {shown_path(urdf)} has {info.st_size} bytes, more than the limit of "
                         f"{limits.URDF_FILE_BYTES}")
    return urdf


@contextlib.contextmanager
def captured_stderr():
    """Collect what C++ code writes to file descriptor 2 (urdfdom prints its parse errors there)
    into the yielded list, instead of the terminal."""
    lines: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as capture:
        os.dup2(capture.fileno(), 2)
        try:
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            capture.seek(0)
            text = capture.read(1 << 16).decode("utf-8", "replace")
            lines.extend(line.strip() for line in text.splitlines() if line.strip())


def _per_joint(source: str, names: list[str], what: str, values, low: float, high: float) -> dict[str, float]:
    """A mapping of joint names to numbers in [low, high] (``friction``, ``mass_scale``), checked."""
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise ModelError.of(what, values, "must map joint names to numbers")
    checked = {}
    for name, value in values.items():
        if name not in names:
            raise ModelError(f"{shown_path(source)}: {what} names joint {shorten(name)}, not in the model "
                             f"(joints: {listing(names)})", f"{what}.{name}", value)
        bound = f">= {low:g}" if high == np.inf else f"in [{low:g}, {high:g}]"
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise ModelError(f"{shown_path(source)}: {what} of {shorten(name)} must be a number {bound}, "
                             f"got {shorten(value)}", f"{what}.{name}", value)
        if not (np.isfinite(float(value)) and low <= float(value) <= high):
            raise ModelError(f"{shown_path(source)}: {what} of {shorten(name)} must be {bound}, "
                             f"got {float(value)}", f"{what}.{name}", value)
        checked[name] = float(value)
    return checked


def _parsed(urdf: str, parse):
    """``parse()``, its failure a ModelError naming the URDF with urdfdom's first lines."""
    failure = None
    with captured_stderr() as printed:
        try:
            parsed = parse()
        except Exception as e:
            failure = e
    if failure is not None:
        detail = "; ".join(printed[:2]) or str(failure)
        raise ModelError(f"URDF {shown_path(urdf)} could not be parsed by Pinocchio: "
                         f"{shorten_text(detail)}") from failure
    return parsed


def read_urdf(urdf: str) -> str:
    """The text of a URDF given as a file path or as ``example-robot-data:NAME``."""
    path = resolve_urdf(urdf)
    try:
        with open(path, "rb") as f:
            data = f.read(limits.URDF_FILE_BYTES + 1)
    except OSError as e:
        raise ModelError(f"URDF file {shown_path(urdf)} cannot be read: {e.strerror}") from None
    if len(data) > limits.URDF_FILE_BYTES:
        raise ModelError(f"URDF {shown_path(urdf)} has more than the limit of {limits.URDF_FILE_BYTES} bytes")
    return data.decode("utf-8", "replace")


def _python_model(urdf: str, xml: str) -> "pin.Model":
    """Pinocchio's model of the URDF text ``xml`` (read from ``urdf``) by its Python bindings."""
    import pinocchio as pin

    return _parsed(urdf, lambda: pin.buildModelFromXML(xml))


def load_model(urdf: str) -> "pin.Model":
    """Pinocchio's model of a URDF given as a file path or as ``example-robot-data:NAME``."""
    return _python_model(urdf, read_urdf(urdf))


def _eigenvalues(inertia: np.ndarray) -> np.ndarray:
    """The eigenvalues of a symmetric 3 x 3 inertia tensor, computed on it scaled to its largest
    entry (a URDF's 1e308 overflows LAPACK's own scaling); NaN where an entry is not finite."""
    scale = float(np.abs(inertia).max()) if inertia.size else 0.0
    if not np.isfinite(scale):
        return np.full(3, np.nan)
    if scale == 0.0:
        return np.zeros(3)
    unit = inertia / scale
    try:
        return np.linalg.eigvalsh(0.5 * (unit + unit.T)) * scale
    except np.linalg.LinAlgError:  # pragma: no cover - a finite symmetric 3 x 3 converges
        return np.full(3, np.nan)


class Robot:
    """A Pinocchio model with passive joints, viscous friction and gravity.

    Args:
        model: A Pinocchio model whose joints all have one degree of freedom.
        passive: Names of the joints without actuators (at least one, not all).
        friction: Viscous coefficients per joint name [N s/m or N m s/rad]; joints not named keep
            ``model.damping`` (the URDF's ``<dynamics damping>``).
        gravity: Gravity vector [m/s^2]; ``None`` keeps the model's.
        source: Where the model came from (for messages).
        mass_scale: A factor per joint name on the mass and rotational inertia of the body that
            joint moves (its child link and everything fixed to it; the centre of mass stays),
            as :func:`uaplan.identify` estimates them; joints not named keep the URDF's.
    """

    def __init__(
        self,
        model: "pin.Model",
        passive: Sequence[str],
        friction: Mapping[str, float] | None = None,
        gravity: npt.ArrayLike | None = None,
        source: str = "<model>",
        mass_scale: Mapping[str, float] | None = None,
    ):
        import pinocchio as pin

        if not isinstance(model, pin.Model):
            raise ModelError.of("model", model, "must be a pinocchio.Model (or use Robot.from_urdf(path, passive))")
        self._setup(BodyTree.from_model(model), model.copy(), None, passive, friction, gravity, source, mass_scale)

    def _setup(self, tree: BodyTree, model, xml: str | None, passive, friction, gravity, source: str,
               mass_scale) -> None:
        """Check the tree and the passive list, and apply friction, mass scales and gravity: to the
        tree, and to the Pinocchio model when there is one (else to it when it is built, from
        ``xml``, :attr:`model`)."""
        self.source = source
        self._xml = xml
        #: Joints of the URDF held at a value (:meth:`from_urdf`'s ``locked``), not in the model.
        self.locked: dict[str, float] = {}
        names = list(tree.names)
        if len(names) < 2:
            raise ModelError(f"{shown_path(source)}: a robot needs at least two joints, found {names}")
        if isinstance(passive, str):
            passive = [passive]  # one joint's name, not its letters
        if not isinstance(passive, (list, tuple)) or not all(isinstance(p, str) for p in passive):
            raise ModelError.of("passive", passive, "must be a list of joint names")
        passive = list(passive)
        for i, p in enumerate(passive):
            if p not in names:
                raise ModelError(f"{shown_path(source)}: passive joint {shorten(p)} not in the model "
                                 f"(joints: {listing(names)})",
                                 f"passive[{i}]", p)
        if not passive:
            raise ModelError(f"{shown_path(source)}: the passive list names no joint (joints: {listing(names)})",
                             "passive", passive)
        if len(set(passive)) == len(names):
            raise ModelError(
                f"{shown_path(source)}: the passive list names every joint ({', '.join(names)}); "
                "at least one must be actuated", "passive", passive
            )
        joints = []
        for j, name in enumerate(names):
            kind = _joint_kind(tree.shortnames[j], tree.nq[j], tree.nv[j])
            if kind is None:
                raise ModelError(
                    f"{shown_path(source)}: joint {shorten(name)} is a {tree.shortnames[j]} "
                    f"(nq={tree.nq[j]}, nv={tree.nv[j]}); only revolute, prismatic and continuous joints are supported"
                )
            joints.append(Joint(name, kind, tree.idx_q[j], tree.idx_v[j], name in passive))
        self.joints: tuple[Joint, ...] = tuple(joints)
        for j, name in enumerate(names):
            mass, rotational = float(tree.masses[j]), tree.rotational_inertias[j]
            if not (np.isfinite(mass) and mass >= 0):
                raise ModelError(f"{shown_path(source)}: the link after joint {shorten(name)} has mass "
                                 f"{mass:g}; "
                                 "a mass must be >= 0")
            eig = _eigenvalues(rotational)
            if not (np.all(np.isfinite(eig)) and eig.min() >= -1e-12 * max(1.0, abs(eig).max())):
                raise ModelError(f"{shown_path(source)}: the link after joint {shorten(name)} has an "
                                 "inertia tensor that is not "
                                 f"positive semi-definite (eigenvalues {', '.join(f'{v:.3g}' for v in eig)})")

        damping = np.array(tree.damping, dtype=float)
        for name, value in _per_joint(source, names, "friction", friction, 0.0, limits.FRICTION).items():
            damping[self.joint(name).idx_v] = value
        self.mass_scale = _per_joint(source, names, "mass_scale", mass_scale, *limits.MASS_SCALE)
        masses, rotational_inertias = tree.masses.copy(), tree.rotational_inertias.copy()
        for name, factor in self.mass_scale.items():
            j = names.index(name)
            masses[j] *= factor
            rotational_inertias[j] *= factor
        for joint in self.joints:
            value = float(damping[joint.idx_v])
            if not (np.isfinite(value) and 0 <= value <= limits.FRICTION):
                raise ModelError(f"{shown_path(source)}: joint {shorten(joint.name)} has "
                                 f"<dynamics damping=\"{value:g}\"> in the URDF; viscous friction must be in "
                                 f"[0, {limits.FRICTION:g}] (robot.friction overrides it)")
        g = tree.gravity
        if gravity is not None:
            try:
                g = np.asarray(gravity, dtype=float)
            except (TypeError, ValueError):
                g = np.zeros(0)
            if g.shape != (3,) or not np.all(np.isfinite(g)):
                raise ModelError(f"{shown_path(source)}: gravity must be three finite numbers, got {shorten(gravity)}",
                                 "gravity", gravity)
        self.tree = replace(tree, damping=damping, masses=masses, rotational_inertias=rotational_inertias,
                            gravity=np.array(g, dtype=float))
        self._model = None if model is None else self._applied(model)
        self._data = None

        self.active_joints = tuple(j for j in self.joints if not j.passive)
        self.passive_joints = tuple(j for j in self.joints if j.passive)
        self.nv = self.tree.nv_total
        self.m = len(self.active_joints)
        self.n_passive = len(self.passive_joints)
        self.state_dim = 2 * self.nv
        # Velocity indices (rows of M and N) of the two groups, in model order.
        self.idx_a = np.array([j.idx_v for j in self.active_joints], dtype=int)
        self.idx_b = np.array([j.idx_v for j in self.passive_joints], dtype=int)
        # State slices: x = (q_a, dq_a, q_b, dq_b).
        m, nb = self.m, self.n_passive
        self.x_qa = slice(0, m)
        self.x_va = slice(m, 2 * m)
        self.x_qb = slice(2 * m, 2 * m + nb)
        self.x_vb = slice(2 * m + nb, 2 * m + 2 * nb)
        # For each planning coordinate (in v order): its position index in x.
        self.pos_in_x = np.empty(self.nv, dtype=int)
        self.pos_in_x[self.idx_a] = np.arange(m)
        self.pos_in_x[self.idx_b] = 2 * m + np.arange(nb)
        self.vel_in_x = self.pos_in_x + np.where(np.isin(np.arange(self.nv), self.idx_a), m, nb)
        linear = [j for j in self.joints if j.kind != "continuous"]
        circular = [j for j in self.joints if j.kind == "continuous"]
        self._lin_q = np.array([j.idx_q for j in linear], dtype=int)
        self._lin_v = np.array([j.idx_v for j in linear], dtype=int)
        self._circ_q = np.array([j.idx_q for j in circular], dtype=int)
        self._circ_v = np.array([j.idx_v for j in circular], dtype=int)
        self._q = np.zeros(self.tree.nq_total)  # Pinocchio's neutral configuration
        self._q[self._circ_q] = 1.0  # (cos, sin) of a continuous joint's zero angle
        self.damping = self.tree.damping.copy()
        self.damping.setflags(write=False)
        self.damping_b = self.damping[self.idx_b].copy()
        self.damping_a = self.damping[self.idx_a].copy()

    def _applied(self, model):
        """``model`` (this robot's own copy) with the tree's friction, mass scales and gravity."""
        import pinocchio as pin

        model.damping[:] = self.tree.damping
        for name in self.mass_scale:
            j = model.getJointId(name)
            k = j - 1
            model.inertias[j] = pin.Inertia(float(self.tree.masses[k]), model.inertias[j].lever,
                                            np.array(self.tree.rotational_inertias[k]))
        model.gravity.linear = self.tree.gravity
        return model

    @property
    def model(self) -> "pin.Model":
        """The ``pinocchio.Model`` (with this robot's friction, mass scales and gravity), built
        on first use from the URDF document the tree was read from."""
        if self._model is None:
            assert self._xml is not None
            model = _python_model(self.source, self._xml)
            if tuple(model.names[j] for j in range(1, model.njoints)) != self.tree.names:  # pragma: no cover
                raise ModelError(f"{shown_path(self.source)}: Pinocchio's Python parser read other joints "
                                 "than its compiled one")
            self._model = self._applied(model)
        return self._model

    @property
    def data(self) -> "pin.Data":
        """Pinocchio's data of :attr:`model` (built with it)."""
        if self._data is None:
            self._data = self.model.createData()
        return self._data

    # ----------------------------------------------------------------------------------------
    @classmethod
    def from_urdf(
        cls,
        urdf: "str | os.PathLike[str]",
        passive: Sequence[str],
        friction: Mapping[str, float] | None = None,
        gravity: npt.ArrayLike | None = None,
        mass_scale: Mapping[str, float] | None = None,
        locked: Mapping[str, float] | None = None,
    ) -> "Robot":
        """Load a URDF file (or ``example-robot-data:NAME``) with its passive joints; ``locked``:
        joints held at a value (made fixed joints there, :mod:`uaplan.locking`)."""
        if not isinstance(urdf, (str, os.PathLike)):
            raise ModelError.of("urdf", urdf, f"must be a URDF file path or {EXAMPLE_ROBOT_DATA_PREFIX}NAME")
        urdf = os.fspath(urdf)
        xml = read_urdf(urdf)
        locked = dict(locked or {})
        if locked:
            from .locking import locked_xml

            for name in passive if isinstance(passive, (list, tuple)) else [passive]:
                if name in locked:
                    raise ModelError.of(f"locked.{name}", locked[name], f"joint {name} is also passive: a locked "
                                        "joint is neither passive nor actuated")
            xml = locked_xml(xml, locked, urdf)
        robot = cls._from_xml(urdf, xml, passive, friction, gravity, mass_scale)
        robot.locked = locked
        return robot

    @classmethod
    def _from_xml(cls, urdf: str, xml: str, passive, friction, gravity, mass_scale) -> "Robot":
        tree = _parsed(urdf, lambda: BodyTree.from_xml(xml))
        if tree is None:  # no compiled kernel: Pinocchio's Python parser
            robot = cls(_python_model(urdf, xml), passive, friction=friction, gravity=gravity, source=urdf,
                        mass_scale=mass_scale)
            robot._xml = xml  # (what mimic_joints reads; the model is built)
            return robot
        robot = cls.__new__(cls)
        robot._setup(tree, None, xml, passive, friction, gravity, urdf, mass_scale)
        return robot

    def joint(self, name: str) -> Joint:
        """The joint called ``name``."""
        for j in self.joints:
            if j.name == name:
                return j
        raise ModelError(
            f"{shown_path(self.source)}: joint {shorten(name)} not in the model "
            f"(joints: {', '.join(j.name for j in self.joints)})"
        )

    @property
    def mimic_joints(self) -> dict[str, str]:
        """The URDF's ``<mimic>`` joints in the model, each with the joint it mimics: planned as
        joints of their own (:mod:`uaplan.locking`)."""
        if self._xml is None:
            return {}
        from .locking import mimic_joints

        names = set(self.joint_names)
        return {f: leader for f, leader in mimic_joints(self._xml).items() if f in names}

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    @property
    def gravity(self) -> np.ndarray:
        return self.tree.gravity.copy()

    @property
    def state_labels(self) -> list[str]:
        """Names of the state components in the order of x."""
        a, b = self.active_joints, self.passive_joints
        return (
            [f"{j.name}.position" for j in a]
            + [f"{j.name}.velocity" for j in a]
            + [f"{j.name}.position" for j in b]
            + [f"{j.name}.velocity" for j in b]
        )

    def state_index(self, joint: str, quantity: str) -> int:
        """Index in x of a joint's ``position`` or ``velocity``."""
        j = self.joint(joint)
        if quantity == "position":
            return int(self.pos_in_x[j.idx_v])
        if quantity == "velocity":
            return int(self.vel_in_x[j.idx_v])
        raise ModelError(f"quantity must be 'position' or 'velocity', got {shorten(quantity)}")

    # ----------------------------------------------------------------------------------------
    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Planning coordinates and velocities (both in v order) of a state x."""
        return x[self.pos_in_x], x[self.vel_in_x]

    def configuration(self, theta: np.ndarray) -> np.ndarray:
        """Pinocchio's q for planning coordinates theta (angles of continuous joints unwrapped).

        The returned array is reused by the next call: copy it to keep it.
        """
        q = self._q
        q[self._lin_q] = theta[self._lin_v]
        if self._circ_q.size:
            angle = theta[self._circ_v]
            q[self._circ_q] = np.cos(angle)
            q[self._circ_q + 1] = np.sin(angle)
        return q

    def state(self, positions: Mapping[str, float], velocities: Mapping[str, float]) -> np.ndarray:
        """A state x from per-joint positions and velocities (missing joints are zero)."""
        x = np.zeros(self.state_dim)
        for name, value in positions.items():
            x[self.state_index(name, "position")] = value
        for name, value in velocities.items():
            x[self.state_index(name, "velocity")] = value
        return x

    def end_effector(self) -> tuple[int, np.ndarray]:
        """The end of the last link: (joint id, offset in that joint's frame).

        The URDF frame attached to the last joint farthest from it (a fixed ``tip`` frame, for
        instance); without one, the point twice as far as the last link's centre of mass, which
        is the end of a uniform rod.
        """
        tree = self.tree
        last = tree.njoints
        offsets = [p[:3, 3] for p, parent in zip(tree.frame_placements, tree.frame_parents) if parent == last]
        offset = max(offsets, key=np.linalg.norm, default=np.zeros(3))
        if np.linalg.norm(offset) < 1e-9:
            offset = 2.0 * tree.levers[last - 1]
        return last, np.array(offset, dtype=float)

    def link_points(self, theta: np.ndarray) -> tuple[np.ndarray, list[tuple[int, int]]]:
        """World positions of every joint and of the end effector, with the segments joining them.

        Returns:
            ``(points, segments)``: points (njoints + 1, 3), the world origin first and the end
            effector last; segments as index pairs (parent, child) of the links.
        """
        import pinocchio as pin

        q = self.configuration(np.asarray(theta, float))
        pin.forwardKinematics(self.model, self.data, q)
        points = [np.array(self.data.oMi[j].translation) for j in range(self.model.njoints)]
        # links between joints; the placement of the first joint in the world is not a link
        segments = [(int(self.model.parents[j]), j) for j in range(1, self.model.njoints) if self.model.parents[j] > 0]
        joint, offset = self.end_effector()
        points.append(np.array(self.data.oMi[joint].act(offset)))
        segments.append((joint, len(points) - 1))
        return np.array(points), segments

    def mass_matrix(self, x: np.ndarray) -> np.ndarray:
        """The joint-space inertia M(q) at the configuration of state x (CRBA, symmetric): by the
        compiled kernel where it is built, else by Pinocchio's Python bindings."""
        from .kernel import select

        x = np.asarray(x, dtype=float)
        compiled = select(self, "auto")
        if compiled is not None:
            return np.array(compiled.mass_matrix(x))
        import pinocchio as pin

        theta, _ = self.split(x)
        M = np.array(pin.crba(self.model, self.data, self.configuration(theta)))
        return np.triu(M) + np.triu(M, 1).T

    def check_inertia(self, x: np.ndarray) -> None:
        """Refuse a robot whose passive-joint inertia M_bb is singular at state x."""
        M = self.mass_matrix(x)
        Mbb = M[np.ix_(self.idx_b, self.idx_b)]
        eig = np.linalg.eigvalsh(0.5 * (Mbb + Mbb.T))
        scale = max(np.abs(np.diag(M)).max(), 1e-300)
        if eig.min() <= 1e-10 * scale:
            names = ", ".join(j.name for j in self.passive_joints)
            raise ModelError(
                f"{shown_path(self.source)}: the inertia M_bb of the passive joints ({names}) is singular "
                f"(smallest eigenvalue {eig.min():.3g}); a passive joint needs a massive link after it"
            )

    def __repr__(self) -> str:
        a = ", ".join(j.name for j in self.active_joints)
        b = ", ".join(j.name for j in self.passive_joints)
        return f"Robot({self.source!r}, active=[{a}], passive=[{b}])"
