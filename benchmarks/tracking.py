"""Closed loop against open loop under model error, on the shipped swing-ups.

    python benchmarks/tracking.py [--trials 100] [--cases pr_friction,rr_friction,...]
        [--weights 10,0.01,1000 --weights 1,0.001,1e6] [--identify]

For each case: the plan of its task file, then Monte-Carlo trials of the true robot
(uaplan/closed_loop.py: link masses and inertias +-5%, friction +-10%, start +-0.01, torques held
at 1 kHz, seeded) open loop and closed loop with the time-varying LQR gains of uaplan/tracking.py
for each weight set (Q, R, Q_f as state, control, final; default uaplan's 10, 0.001, 1e6): the
terminal error's median, 90th percentile and worst, and the share of trials ending within 0.05.
With --identify, each robot runs a second time after its masses and friction are identified from
its closed-loop run and the plan is replanned on that model (uaplan track --identify): the row
"identified", with the time per trial of identification, replan, gains and run.
"""

from __future__ import annotations

import argparse
import os
import sys
import time


HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import uaplan  # noqa: E402
from uaplan.closed_loop import ModelUncertainty, simulate_closed_loop  # noqa: E402
from uaplan.tracking import TrackingWeights, tracking_gains  # noqa: E402

CASES = ["pr_friction", "rr_friction", "acrobot_swing_up", "pendubot_swing_up"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--weights", action="append", default=None, help="Q,R,Q_f (repeatable)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--input", default="torque", choices=("torque", "acceleration"),
                        help="what the gains act on (default torque, uaplan's default)")
    parser.add_argument("--identify", action="store_true", help="also the second run after identification")
    args = parser.parse_args()
    weights = [tuple(float(v) for v in w.split(",")) for w in (args.weights or ["10,0.001,1e6"])]
    print(f"{'case':18s} {'loop':26s} {'median':>9s} {'p90':>9s} {'worst':>9s} {'<= 0.05':>8s} {'time [s]':>9s}")
    for name in args.cases.split(","):
        task = uaplan.load_task(os.path.join(os.path.dirname(HERE), "examples", f"{name}.yaml"))
        problem = task.problem
        result = uaplan.plan(problem)
        if not result.success:  # rr_friction_restarts.yaml: its header asks for --restarts 4
            result = uaplan.plan(problem, restarts=4)
        open_done = False
        for q, r, qf in weights:
            started = time.perf_counter()
            gains = tracking_gains(problem, result, weights=TrackingWeights(q, r, qf), input=args.input)
            mc = simulate_closed_loop(problem, result, gains, trials=args.trials, error=ModelUncertainty(),
                                      seed=args.seed, open_loop=not open_done, identify=args.identify,
                                      weights=TrackingWeights(q, r, qf))
            elapsed = time.perf_counter() - started
            rows = [("open", "open")] if not open_done else []
            rows.append((f"{args.input[:3]} Q={q:g} R={r:g} Qf={qf:g}", "closed"))
            if args.identify:
                rows.append(("  identified, replanned", "identified"))
            for label, closed in rows:
                s = mc.statistics(closed)
                print(f"{name:18s} {label:26s} {s['median']:9.3g} {s['p90']:9.3g} {s['worst']:9.3g} "
                      f"{100 * s['success']:7.0f}% {elapsed:9.1f}", flush=True)
            open_done = True


if __name__ == "__main__":
    main()
