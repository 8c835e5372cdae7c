"""Start-up cost: what importing uaplan's command line and running a command take, side by side.

    python benchmarks/startup.py [--repeat 9]

Each row is the median of ``repeat`` fresh interpreters, all in one run (this machine's timings
vary by up to 1.5x between runs):

* wall time of ``python -c pass`` (the interpreter), ``import numpy``, ``import pinocchio``,
  ``import uaplan.cli``, ``import uaplan.cli`` then ``import uaplan.task`` (what ``uaplan check``
  loads), and ``uaplan --help``;
* ``python -X importtime -c "import uaplan.cli"``: the cumulative import time of ``uaplan.cli``
  itself, the issue's figure (interpreter start-up excluded).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

ROWS = [
    ("python -c pass", [sys.executable, "-c", "pass"]),
    ("import numpy", [sys.executable, "-c", "import numpy"]),
    ("import pinocchio", [sys.executable, "-c", "import pinocchio"]),
    ("import uaplan.cli", [sys.executable, "-c", "import uaplan.cli"]),
    ("import uaplan.cli, uaplan.task", [sys.executable, "-c", "import uaplan.cli, uaplan.task"]),
    ("uaplan --help", [sys.executable, "-m", "uaplan.cli", "--help"]),
]


def wall(argv: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(argv, check=True, capture_output=True, cwd=ROOT)
    return time.perf_counter() - started


def import_time(module: str) -> float:
    """The cumulative -X importtime figure of ``module`` [s]."""
    run = subprocess.run([sys.executable, "-X", "importtime", "-c", f"import {module}"], check=True,
                         capture_output=True, text=True, cwd=ROOT)
    for line in run.stderr.splitlines():
        parts = line.split("|")
        if len(parts) == 3 and parts[2].strip() == module:
            return int(parts[1]) * 1e-6
    raise RuntimeError(f"no import time for {module}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()
    print(f"{'what':34s} {'median [s]':>11s} {'min [s]':>9s}   ({args.repeat} fresh interpreters each)")
    for label, argv in ROWS:
        times = [wall(argv) for _ in range(args.repeat)]
        print(f"{label:34s} {statistics.median(times):11.3f} {min(times):9.3f}", flush=True)
    for module in ("uaplan.cli", "uaplan"):
        times = [import_time(module) for _ in range(args.repeat)]
        print(f"{'-X importtime: ' + module:34s} {statistics.median(times):11.3f} {min(times):9.3f}", flush=True)


if __name__ == "__main__":
    main()
