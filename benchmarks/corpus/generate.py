"""A corpus of planning tasks that are feasible by construction, drawn from a seed.

    python benchmarks/corpus/generate.py [--seed 2026] [--count 320] [--out benchmarks/corpus]
    python benchmarks/corpus/generate.py --seed 2027 --count 40 --obstacles --append   # + 40 with a ball

Each task is drawn as a user would meet one, and its feasibility is known because a plan for it
is drawn first:

1. a robot and its passive joints (the shipped URDFs, example-robot-data's double pendulum as an
   acrobot and a pendubot, arms of 6-9 joints - ur5, kinova, xarm7, panda - with one or two
   motors failed), a basis and its size, a horizon and a start;
2. controls lambda* in that basis, their size from near motions to swing-ups;
3. lambda*'s motion, re-simulated densely (uaplan.verify: DOP853 at 20 001+ samples): its end
   state is the goal, or the end point of a frame on chosen axes;
4. bounds of every kind (a joint's position, ``joint: all`` velocities, an active joint's
   acceleration or torque, the URDF's limits) set to lambda*'s own range widened by a margin of
   2-30% of it (narrow ones included, as real limits are), and obstacles (spheres) placed on
   the path of the default first guess's links, where lambda*'s links keep the clearance;
5. the task file written with no solver or discretization key but ``tolerance`` and no
   ``control.initial`` (uaplan's default first guess: what a user gets), read back through
   uaplan.load_task, and lambda* verified again on it: its terminal error below the tolerance
   and every bound held. A task whose certificate fails is not kept.

Writes ``tasks/NNN-ROBOT-....yaml`` and ``certificates.json`` (lambda* and the features the
corpus report groups failures by: robot, passive joints, basis, bound kinds, goal kind,
obstacles, difficulty). The draw depends on the seed alone; a second corpus "built the same
way with other seeds" is ``--seed N --out DIR``.

The corpus in the repository is two draws (``certificates.json``'s ``draws``): tasks 000-319 of
``--seed 2026 --count 320``, drawn by this script as of commit 557d806, whose obstacle placement
had two faults (it asked the first guess's motion to reach the goal, and probed with a clearance
bound uaplan refuses), so that every draw given an obstacle was dropped and none has one; then
the obstacle tasks ``NNN-...-ball`` of ``--seed 2027 --obstacles --append``, one sphere each,
drawn with both faults mended.  (Drawn again today, seed 2026 would place obstacles in a quarter
of the draws on robots with collision geometry and give other tasks.)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings
from dataclasses import dataclass, field

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TASKS = os.path.join(HERE, "tasks")  # where the task files are (their URDF paths are relative to it)

#: The widening of lambda*'s range that makes a bound: a fraction of the range, drawn in this
#: interval (log-uniform, so that narrow margins are as common as wide ones).
MARGIN = (0.02, 0.30)
#: Largest passive excursion [rad or m] kept: beyond it the motion spins, and its end state is
#: chaos rather than a goal anybody asks for.
MAX_EXCURSION = 3.0 * math.pi
#: Largest joint speed kept [rad/s or m/s].
MAX_SPEED = 30.0
#: The share of the draws on a robot with collision geometry that get an obstacle.  (Until the
#: obstacle tasks were appended, a placement check asked the first guess's motion to reach the
#: goal, so that no obstacle was ever placed: the first 320 tasks have none.)
OBSTACLE_SHARE = 0.25


@dataclass(frozen=True)
class RobotSpec:
    """A robot the corpus draws from.

    ``passive``: the passive sets to draw from; ``frame``/``axes``: a frame goal's point and the
    world axes it may constrain; ``start``: per joint, the interval a start position is drawn in
    (default: the URDF limits shrunk by 20%, or +-1 rad); ``sigma``: the interval of the controls'
    size [rad/s^2 or m/s^2]; ``horizon``: of T [s]; ``weight``: how often it is drawn;
    ``obstacles``: whether spheres may be placed (the URDF has collision geometry).
    """

    name: str
    urdf: str
    passive: tuple[tuple[str, ...], ...]
    frame: str
    axes: tuple[str, ...]
    sigma: tuple[float, float]
    horizon: tuple[float, float]
    weight: float = 1.0
    start: dict = field(default_factory=dict)
    obstacles: bool = False
    friction: tuple[float, float] | None = (0.0, 0.3)
    point: tuple[float, float, float] | None = None


HANG = {"joint1": (-0.3, 0.3), "joint2": (-0.3, 0.3)}
ROBOTS = (
    RobotSpec("pr", "urdf/pr.urdf", (("pendulum",),), "tip", ("xz",), (0.5, 15.0), (1.0, 2.5), 1.2,
              {"cart": (-0.3, 0.3), "pendulum": (-math.pi / 2 - 0.3, -math.pi / 2 + 0.3)}, obstacles=True),
    RobotSpec("rr", "urdf/rr.urdf", (("elbow",), ("shoulder",)), "tip", ("xy",), (0.5, 10.0), (1.0, 3.0), 1.5,
              {"shoulder": (-1.0, 1.0), "elbow": (-1.5, 1.5)}, obstacles=True),
    RobotSpec("rrr", "urdf/rrr.urdf", (("wrist",), ("elbow",), ("elbow", "wrist")), "link3", ("xy",),
              (0.5, 8.0), (1.5, 3.0), 1.2, {"shoulder": (-1.0, 1.0), "elbow": (-1.2, 1.2), "wrist": (-1.2, 1.2)},
              obstacles=True, point=(0.3, 0.0, 0.0)),
    RobotSpec("acrobot", "example-robot-data:double_pendulum", (("joint1",),), "link2", ("yz", "y"),
              (0.5, 10.0), (1.5, 4.0), 1.0, HANG, friction=(0.0, 0.1), point=(0.0, 0.0, 0.2)),
    RobotSpec("pendubot", "example-robot-data:double_pendulum", (("joint2",),), "link2", ("yz", "y"),
              (0.5, 10.0), (1.5, 4.0), 1.0, HANG, friction=(0.0, 0.1), point=(0.0, 0.0, 0.2)),
    RobotSpec("ur5", "example-robot-data:ur5", (("wrist_1_joint",), ("elbow_joint",), ("wrist_1_joint", "wrist_3_joint")),
              "tool0", ("xyz", "xy"), (0.3, 3.0), (1.5, 3.0), 1.0,
              {"shoulder_lift_joint": (-1.9, -1.2), "elbow_joint": (1.2, 1.9), "wrist_1_joint": (-1.9, -1.2),
               "wrist_2_joint": (-1.9, -1.2)}, obstacles=True),
    RobotSpec("kinova", "example-robot-data:kinova", (("j2s6s200_joint_5",), ("j2s6s200_joint_3",)),
              "j2s6s200_end_effector", ("xyz",), (0.3, 3.0), (1.5, 3.0), 0.8),
    RobotSpec("xarm7", "example-robot-data:xarm7", (("joint6",), ("joint4",), ("joint2", "joint6")),
              "link_eef", ("xyz",), (0.3, 3.0), (1.5, 3.0), 0.8, obstacles=True, friction=None),
    RobotSpec("panda", "example-robot-data:panda", (("panda_joint7",), ("panda_joint4",), ("panda_joint2", "panda_joint6")),
              "panda_hand_tcp", ("xyz",), (0.3, 3.0), (1.5, 3.0), 0.8,
              {"panda_finger_joint1": (0.01, 0.03), "panda_finger_joint2": (0.01, 0.03)}),
)
BASES = {"fourier": ("harmonics", 2, 5), "legendre": ("degree", 3, 7), "bspline": ("knots", 4, 8)}
KINDS = ("position", "velocity", "acceleration", "torque", "urdf_limit")


def _loguniform(rng, low: float, high: float) -> float:
    return float(math.exp(rng.uniform(math.log(low), math.log(high))))


class Draw:
    """One task being drawn: the robot and everything the draws so far fixed."""

    def __init__(self, rng: np.random.Generator, spec: RobotSpec, index: int):
        import uaplan

        self.rng, self.spec, self.index = rng, spec, index
        self.passive = list(spec.passive[rng.integers(len(spec.passive))])
        self.urdf = spec.urdf if spec.urdf.startswith("example-robot-data:") else os.path.join(ROOT, spec.urdf)
        self.robot = uaplan.Robot.from_urdf(self.urdf, passive=self.passive)
        model = self.robot.model
        self.names = self.robot.joint_names
        self.active = [j.name for j in self.robot.active_joints]
        self.limits = {}
        for joint in self.robot.joints:
            pin_joint = model.joints[model.getJointId(joint.name)]
            lo, hi = model.lowerPositionLimit[pin_joint.idx_q], model.upperPositionLimit[pin_joint.idx_q]
            vel, eff = model.velocityLimit[pin_joint.idx_v], model.effortLimit[pin_joint.idx_v]
            continuous = pin_joint.nq == 2
            self.limits[joint.name] = (None if continuous or hi <= lo else (float(lo), float(hi)),
                                       float(vel) if vel > 0 else None, float(eff) if eff > 0 else None)

    def robot_section(self) -> dict:
        section = {"urdf": self.spec.urdf if self.spec.urdf.startswith("example-robot-data:")
                   else os.path.relpath(os.path.join(ROOT, self.spec.urdf), TASKS),
                   "passive": self.passive}
        if self.spec.friction is not None and self.rng.random() < 0.7:
            low, high = self.spec.friction
            section["friction"] = {j: round(float(self.rng.uniform(low, high)), 3) for j in self.passive}
        return section

    def start(self) -> dict:
        start = {}
        for name in self.names:
            interval = self.spec.start.get(name)
            if interval is None:
                limits = self.limits[name][0]
                if limits is not None and limits[1] - limits[0] < 10:
                    middle, half = (limits[0] + limits[1]) / 2, (limits[1] - limits[0]) / 2
                    interval = (middle - 0.6 * half, middle + 0.6 * half)
                else:
                    interval = (-1.0, 1.0)
            start[name] = [round(float(self.rng.uniform(*interval)), 4), 0.0]
        return start

    def controls(self, n_functions: int, scale: float) -> np.ndarray:
        m = len(self.active)
        decay = 1.0 / (1.0 + 0.5 * np.arange(n_functions))
        lam = self.rng.normal(0.0, 1.0, (m, n_functions)) * scale * decay
        for j, name in enumerate(self.active):  # a finger's controls stay as small as its range
            limits = self.limits[name][0]
            if limits is not None and limits[1] - limits[0] < 0.2:
                lam[j] *= 0.01
        return lam.ravel()


def _probe_bounds() -> list[dict]:
    """Bounds wide enough never to bind, whose reports give lambda*'s range of every quantity."""
    return [{"joint": "all", "quantity": "position", "lower": -1e3, "upper": 1e3},
            {"joint": "all", "quantity": "velocity", "lower": -1e3, "upper": 1e3},
            {"joint": "all", "quantity": "acceleration", "lower": -1e6, "upper": 1e6},
            {"joint": "all", "quantity": "torque", "lower": -1e6, "upper": 1e6}]


def _ranges(verification) -> dict[str, tuple[float, float]]:
    return {b.label: (b.minimum, b.maximum) for b in verification.bounds}


def _widened(rng, low: float, high: float) -> tuple[float, float, float]:
    margin = _loguniform(rng, *MARGIN)
    width = max(high - low, 1e-3)
    return low - margin * width, high + margin * width, margin


def _bounds(draw: Draw, ranges: dict, rng) -> tuple[list[dict], list[str], float]:
    """Bounds of a random subset of kinds from lambda*'s ranges; (entries, kinds, least margin)."""
    count = rng.choice([0, 1, 1, 2, 2, 3])
    kinds = [str(k) for k in rng.choice(KINDS, size=count, replace=False)] if count else []
    entries, used, least = [], [], 1.0
    for kind in kinds:
        if kind == "position":
            joint = draw.names[rng.integers(len(draw.names))]
            lo, hi, margin = _widened(rng, *ranges[f"{joint}.position"])
            entries.append({"joint": joint, "quantity": "position", "lower": lo, "upper": hi})
        elif kind == "velocity":
            speed = max(max(abs(a), abs(b)) for label, (a, b) in ranges.items() if label.endswith(".velocity"))
            margin = _loguniform(rng, *MARGIN)
            entries.append({"joint": "all", "quantity": "velocity", "lower": -(1 + margin) * speed,
                            "upper": (1 + margin) * speed})
        elif kind in ("acceleration", "torque"):
            joint = draw.active[rng.integers(len(draw.active))]
            label = f"{joint}.{kind}" if kind == "acceleration" else f"{joint}.torque"
            if label not in ranges:
                continue
            lo, hi, margin = _widened(rng, *ranges[label])
            entries.append({"joint": joint, "quantity": kind, "lower": lo, "upper": hi})
        else:  # the URDF's own limits, where lambda*'s motion keeps them with a margin
            fits = []
            for joint in draw.names:
                limits = draw.limits[joint][0]
                if limits is None:
                    continue
                lo, hi = ranges[f"{joint}.position"]
                room = min(lo - limits[0], limits[1] - hi) / (limits[1] - limits[0])
                if room > 0.005:
                    fits.append((joint, room))
            if not fits:
                continue
            if len(fits) == len(draw.names):
                entries.append({"joint": "all", "quantity": "position", "urdf_limit": True})
            else:
                for joint, _ in fits:
                    entries.append({"joint": joint, "quantity": "position", "urdf_limit": True})
            margin = min(room for _, room in fits)
        used.append(kind)
        least = min(least, margin)
    return entries, used, least


def _link_samples(draw: Draw, x: np.ndarray, count: int = 40) -> np.ndarray:
    """World points along the links (midpoints of each segment) at ``count`` times of a motion."""
    robot = draw.robot
    rows = np.linspace(0, len(x) - 1, count).astype(int)
    points = []
    for row in rows:
        theta = robot.split(x[row])[0]
        p, segments = robot.link_points(theta)
        for a, b in segments:
            if np.linalg.norm(p[b] - p[a]) > 1e-6:
                points.append((row, 0.5 * (p[a] + p[b])))
                points.append((row, p[b]))
    return points


def draw_task(rng: np.random.Generator, index: int, obstacle_share: float = OBSTACLE_SHARE) -> tuple[dict, dict] | None:
    """One task mapping and its certificate, or None when the draw is not kept; a robot with
    collision geometry gets an obstacle with probability ``obstacle_share`` (1: only such
    robots are drawn, each with one)."""
    import uaplan

    robots = [s for s in ROBOTS if s.obstacles or obstacle_share < 1.0]
    weights = np.array([s.weight for s in robots])
    spec = robots[rng.choice(len(robots), p=weights / weights.sum())]
    draw = Draw(rng, spec, index)
    basis = list(BASES)[rng.integers(len(BASES))]
    size_key, low, high = BASES[basis]
    size = int(rng.integers(low, high + 1))
    horizon = round(float(rng.uniform(*spec.horizon)), 2)
    task = {"robot": draw.robot_section(), "horizon": horizon, "start": draw.start()}
    task["goal"] = task["start"]
    task["control"] = {"basis": basis, size_key: size}
    problem0 = uaplan.task_from_mapping({**task, "bounds": _probe_bounds()}, TASKS).problem
    scale = _loguniform(rng, *spec.sigma)
    lam = draw.controls(problem0.basis.n_functions, scale)
    with np.errstate(all="ignore"):
        probe = uaplan.verify(problem0, lam)
    if not probe.success or not np.all(np.isfinite(probe.x)):
        return None
    robot = draw.robot
    end = probe.x[-1]
    passive_rows = [robot.state_index(j, "position") for j in draw.passive]
    excursion = float(np.max(np.abs(probe.x[:, passive_rows] - probe.x[0, passive_rows])))
    speeds = [robot.state_index(j, "velocity") for j in draw.names]
    if excursion > MAX_EXCURSION or np.max(np.abs(probe.x[:, speeds])) > MAX_SPEED or excursion < 0.02:
        return None
    ranges = _ranges(probe)
    # the goal: the end state, or the end point of a frame on chosen axes
    if rng.random() < 0.6:
        positions, velocities = robot.split(end)
        goal = {}
        for j, joint in enumerate(robot.joints):
            goal[joint.name] = [float(end[robot.state_index(joint.name, "position")]),
                                float(end[robot.state_index(joint.name, "velocity")])]
        goal_kind = "state"
    else:
        axes = spec.axes[rng.integers(len(spec.axes))]
        offset = spec.point or (0.0, 0.0, 0.0)
        point = uaplan.FrameGoal(robot, spec.frame, np.zeros(3), point=offset).point_position(end)
        position = [float(v) for v in point]
        goal = {"frame": spec.frame, "position": position, "axes": list(axes)}
        if spec.point is not None:
            goal["point"] = list(spec.point)
        goal_kind = f"frame ({len(axes)} axes)"
    task["goal"] = goal
    bounds, kinds, least = _bounds(draw, ranges, rng)
    obstacles = []
    if spec.obstacles and rng.random() < obstacle_share:
        placed = _place_obstacle(draw, task, bounds, lam, rng)
        if placed is None:
            return None
        obstacles, clearance = placed
        bounds.append(clearance)
        kinds.append("clearance")
    if bounds:
        task["bounds"] = bounds
    if obstacles:
        task["obstacles"] = obstacles
    tolerance = float(rng.choice([1e-6, 1e-6, 1e-5, 1e-4]))
    task["solver"] = {"tolerance": tolerance}
    # the certificate, on the task as written and read back
    loaded = uaplan.task_from_mapping(json.loads(json.dumps(task)), TASKS)
    with np.errstate(all="ignore"):
        check = uaplan.verify(loaded.problem, lam)
    if not check.success or check.terminal_error > 0.01 * tolerance or not check.bounds_held:
        return None
    difficulty = "near" if excursion < 0.5 else "far" if excursion < 2.0 else "swing-up"
    certificate = {"lambda": [float(v) for v in lam], "terminal_error": float(check.terminal_error),
                   "features": {"robot": spec.name, "passive": draw.passive, "joints": len(draw.names),
                                "basis": basis, "size": size, "goal": goal_kind, "bounds": kinds,
                                "obstacles": len(obstacles), "difficulty": difficulty,
                                "excursion": round(excursion, 3), "least_margin": round(float(least), 4),
                                "tolerance": tolerance}}
    return task, certificate


def _place_obstacle(draw: Draw, task: dict, bounds: list, lam: np.ndarray, rng) -> tuple[list, dict] | None:
    """A sphere on the path of the default first guess's links that lambda*'s links keep clear
    of, with a clearance bound below lambda*'s least distance; None when no place is found."""
    import uaplan

    problem = uaplan.task_from_mapping(json.loads(json.dumps(task)), TASKS).problem
    lam0 = problem.initial  # uaplan's default first guess: u = 1 on every active joint
    with np.errstate(all="ignore"):
        guess = uaplan.verify(problem, lam0)
        certified = uaplan.verify(problem, lam)
    if not np.all(np.isfinite(guess.x)):  # (the guess misses the goal: only its path matters)
        return None
    candidates = _link_samples(draw, guess.x)
    mine = np.array([p for _, p in _link_samples(draw, certified.x, 200)])
    for _ in range(20):
        _, centre = candidates[rng.integers(len(candidates))]
        radius = round(float(rng.uniform(0.03, 0.08)), 3)
        gap = float(np.min(np.linalg.norm(mine - centre, axis=1))) - radius
        if gap < 0.06:
            continue
        obstacle = {"name": "ball", "shape": "sphere", "radius": radius, "position": [float(v) for v in centre]}
        probe = {**task, "obstacles": [obstacle],
                 "bounds": (bounds or []) + [{"distance": ["all", "ball"], "lower": -10.0}]}
        try:
            problem = uaplan.task_from_mapping(json.loads(json.dumps(probe)), TASKS).problem
        except uaplan.UaplanError:  # the start or the goal touches the ball
            continue
        with np.errstate(all="ignore"):
            report = uaplan.verify(problem, lam)
        least = min(b.minimum for b in report.bounds if b.label.endswith("-ball"))
        if least < 0.02:
            continue
        lower = round(float(least * rng.uniform(0.3, 0.7)), 4)
        return [obstacle], {"distance": ["all", "ball"], "lower": lower}
    return None


def _write_certificates(args, draws: list, drawn: int, certificates: dict) -> None:
    """certificates.json of the draws so far and this one (written to a temporary file, then
    renamed: a reader never sees half of it)."""
    this = {"seed": args.seed, "drawn": drawn, "tasks": len(certificates) - sum(d["tasks"] for d in draws),
            "obstacles": args.obstacles}
    everything = draws + [this]
    path = os.path.join(args.out, "certificates.json")
    with open(path + ".tmp", "w", encoding="utf-8") as out:
        json.dump({"seed": everything[0]["seed"], "drawn": sum(d["drawn"] for d in everything), "draws": everything,
                   "tasks": certificates}, out, indent=0)
        out.write("\n")
    os.replace(path + ".tmp", path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--count", type=int, default=320)
    parser.add_argument("--out", default=HERE)
    parser.add_argument("--obstacles", action="store_true",
                        help="draw only robots with collision geometry, each task with an obstacle")
    parser.add_argument("--append", action="store_true",
                        help="add --count tasks to the corpus in --out (numbered after its last) instead of a new one")
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    rng = np.random.default_rng(args.seed)
    global TASKS
    tasks_dir = TASKS = os.path.join(os.path.abspath(args.out), "tasks")
    os.makedirs(tasks_dir, exist_ok=True)
    certificates, drawn, first, draws = {}, 0, 0, []
    if args.append:
        with open(os.path.join(args.out, "certificates.json"), encoding="utf-8") as f:
            existing = json.load(f)
        certificates, first = existing["tasks"], len(existing["tasks"])
        draws = existing.get("draws", [{"seed": existing["seed"], "drawn": existing["drawn"], "tasks": first}])
    while len(certificates) < first + args.count:
        drawn += 1
        index = len(certificates)
        try:
            kept = draw_task(rng, index, 1.0 if args.obstacles else OBSTACLE_SHARE)
        except Exception as e:  # a draw uaplan refuses (e.g. a start outside a limit): not kept
            print(f"draw {drawn}: not kept ({type(e).__name__}: {str(e)[:120]})", file=sys.stderr)
            kept = None
        if kept is None:
            continue
        task, certificate = kept
        task = json.loads(json.dumps(task))  # plain types (numpy's strings and floats) for YAML
        f = certificate["features"]
        name = f"{index:03d}-{f['robot']}-{f['basis']}-{f['goal'].split()[0]}" + ("-ball" if f["obstacles"] else "")
        header = (f"# corpus task {name} (seed {args.seed}): feasible by construction, its certificate lambda* in\n"
                  f"# certificates.json. passive {f['passive']}, bounds {f['bounds'] or 'none'}, "
                  f"{f['obstacles']} obstacles, {f['difficulty']} (passive excursion {f['excursion']})\n")
        path = os.path.join(tasks_dir, name + ".yaml")
        with open(path + ".tmp", "w", encoding="utf-8") as out:
            out.write(header + yaml.safe_dump(task, sort_keys=False, default_flow_style=None, width=110))
        os.replace(path + ".tmp", path)
        certificates[name] = certificate
        print(f"{name}: kept (draw {drawn})", flush=True)
        _write_certificates(args, draws, drawn, certificates)  # after each task: a stopped draw keeps them
    print(f"{args.count} tasks kept of {drawn} draws ({len(certificates)} in the corpus)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
