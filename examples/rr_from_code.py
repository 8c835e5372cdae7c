"""RR-bar double pendulum with elbow friction (paper Sec. 4.2), with the problem built in code
instead of a task file; then inspect the plan: torques, bound margin, dense re-simulation.

    python examples/rr_from_code.py [OUTPUT_DIR]
"""

import math
import os
import sys

import numpy as np

import uaplan

URDF = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "urdf", "rr.urdf")


def main(out_dir: str = "rr_from_code") -> int:
    robot = uaplan.Robot.from_urdf(URDF, passive=["elbow"], friction={"elbow": 0.15})
    problem = uaplan.Problem(
        robot,
        start=robot.state({"shoulder": 0.0, "elbow": math.pi / 4}, {}),
        goal=robot.state({"shoulder": 0.0, "elbow": -math.pi / 4}, {}),
        basis=uaplan.FourierBasis(harmonics=4, horizon=2.0),
        bounds=[uaplan.Bound(robot.state_index("shoulder", "velocity"), -7.5, 7.5, "shoulder.velocity")],
        settings=uaplan.SolverSettings(gamma=0.5),
    )
    result = uaplan.plan(problem)
    print(result.summary())
    print(f"peak shoulder torque: {np.abs(result.tau).max():.3f} N m")
    print(f"lambda = {np.array2string(result.lam, precision=4)}")
    uaplan.plot_result(problem, result, out_dir)
    return 0 if result.success else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
