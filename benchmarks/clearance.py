"""How fast a clearance bound measures its pairs: uaplan's one ``pin.computeDistances`` call per
state against coal called pair by pair from Python (what uaplan did before), side by side.

    python benchmarks/clearance.py [--repeats 5] [--states 2000]

For each obstacle example, the states of its lambda0 motion's dense re-simulation (the first
``--states`` of them) are measured both ways, interleaved, medians of the repeats; the two must
agree to 1e-9 (the script stops otherwise).  Then the example's whole dense re-simulation with its
clearance report (``uaplan.verify``), as the planner's last stage runs it.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import coal
import numpy as np
import pinocchio as pin

import uaplan
from uaplan.collision import EPA_TOLERANCES, GJK_TOLERANCE
from uaplan.constraints import Clearance

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(os.path.dirname(HERE), "examples", "obstacles")
TASKS = ["rr_post.yaml", "rrr_gap.yaml", "ur5_table_crate.yaml"]


def pair_by_pair(clearance: Clearance, states: np.ndarray) -> np.ndarray:
    """The distances by a coal call per pair from Python, as uaplan measured them before."""
    scene, robot = clearance.scene, clearance.scene.robot
    data, geometry = robot.model.createData(), pin.GeometryData(scene.geometry)
    request, result = coal.DistanceRequest(), coal.DistanceResult()
    request.gjk_tolerance, request.epa_tolerance = GJK_TOLERANCE, EPA_TOLERANCES[0]
    shapes = [g.geometry for g in scene.geometry.geometryObjects]
    out = np.empty((len(states), len(clearance.pairs)))
    for k, x in enumerate(states):
        pin.forwardKinematics(robot.model, data, robot.configuration(robot.split(x)[0]))
        pin.updateGeometryPlacements(robot.model, data, scene.geometry, geometry)
        for row, (i, j) in enumerate(clearance.pairs):
            a, b = geometry.oMg[i], geometry.oMg[j]
            result.clear()
            out[k, row] = coal.distance(shapes[i], coal.Transform3s(a.rotation, a.translation), shapes[j],
                                        coal.Transform3s(b.rotation, b.translation), request, result)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--states", type=int, default=2000)
    args = parser.parse_args()
    print(f"{'task':22s} {'pairs':>5s} {'one call [us/state]':>20s} {'pair by pair':>13s} {'ratio':>6s} "
          f"{'verify [s]':>10s} {'samples':>8s}")
    for name in TASKS:
        task = uaplan.load_task(os.path.join(EXAMPLES, name))
        problem = task.problem
        clearances = [b for b in problem.bounds if isinstance(b, Clearance)]
        states = uaplan.verify(problem, problem.initial).x[: args.states]
        fast, slow = [], []
        for _ in range(args.repeats):
            for clearance in clearances:
                started = time.perf_counter()
                ours = clearance.values(states)
                fast.append((time.perf_counter() - started, clearance))
                started = time.perf_counter()
                theirs = pair_by_pair(clearance, states)
                slow.append((time.perf_counter() - started, clearance))
                if not np.allclose(ours, theirs, rtol=0.0, atol=1e-9):
                    raise SystemExit(f"{name}: the two disagree by {np.abs(ours - theirs).max():.3g}")
        pairs = sum(len(c.pairs) for c in clearances)
        one = statistics.median(t for t, _ in fast) / len(states) * 1e6 * len(clearances)
        each = statistics.median(t for t, _ in slow) / len(states) * 1e6 * len(clearances)
        times = []
        for _ in range(args.repeats):
            started = time.perf_counter()
            v = uaplan.verify(problem, problem.initial)
            times.append(time.perf_counter() - started)
        print(f"{name:22s} {pairs:5d} {one:20.1f} {each:13.1f} {each / one:6.1f} {statistics.median(times):10.2f} "
              f"{len(v.t):8d}", flush=True)


if __name__ == "__main__":
    main()
