"""Fixed upper limits on every size a task file, a result file or a command line can set.

They come from a fixed budget, not from the machine's free memory, so that a refusal is
reproducible: about **1 GiB** of memory for the largest arrays of one plan and about **a minute**
of wall time for its dense re-simulation.  Every limit is documented in ``docs/task_file.md``;
a value outside its range is refused before any work (exit 2 on the command line).
"""

from __future__ import annotations

#: Largest task file read [bytes].
TASK_FILE_BYTES = 1 << 20
#: Longest number expression (``-pi/2``) [characters] and most nodes in its syntax tree.
EXPRESSION_LENGTH = 200
EXPRESSION_NODES = 64
#: Most entries of a list in a task file (``control.initial``, ``bounds``, ...).
LIST_LENGTH = 10_000

#: Horizon T [s]: below the minimum no robot moves measurably, above the maximum the dense
#: re-simulation's samples (20 001 per second) exceed the memory budget.
HORIZON = (1e-3, 100.0)
#: Basis size per control: Fourier harmonics, Legendre degree, B-spline knots.
HARMONICS = 100
DEGREE = 200
KNOTS = 200
#: Most control parameters s (length of lambda).
PARAMETERS = 1000
#: Fixed integration steps on [0, T]: at most, and at least one per basis function (a coarser
#: grid does not see the control, and the Gram matrix (9) of the grid is singular).
STEPS = 100_000
#: The basis table of the planning grid, steps x stages x functions, at most this many numbers
#: (256 MiB).
GRID_TABLE = 1 << 25
#: Shooting segments.
SEGMENTS = 64
#: Iterations, grid refinements, bounds after expansion, initial guesses.
ITERATIONS = 100_000
REFINEMENTS = 10
BOUNDS = 256
RESTARTS = 1000
#: Seed of the random initial guesses: 0 .. 2**32 - 1.
SEED = 2**32 - 1
#: Tolerance on ||e||: below the minimum the dense re-simulation (rtol 1e-11) cannot confirm a
#: plan; above the maximum "the goal is reached" would not be true.
TOLERANCE = (1e-10, 1e-2)
#: The range of solver.optimality_tolerance (the objective's relative projected gradient).
OPTIMALITY_TOLERANCE = (1e-12, 1e-1)
#: The largest weight of an objective's term or of a joint in a weighted effort.
WEIGHT = 1e6
#: Sharpness beta of p(x, beta), the regularization weight rho and the step factors.
BETA = 1e6
#: Largest solver.penalty_step.
PENALTY_STEP = 1e12
#: Stages of solver.grow_obstacles (each one plan).
OBSTACLE_STAGES = 20
REGULARIZATION = 1e6
MAX_STEP = 1.0

#: The dense re-simulation: at most this many DOP853 steps and seconds; a plan that needs more
#: is reported unverified (exit 1).
RESIMULATION_STEPS = 1_000_000
RESIMULATION_SECONDS = 60.0

#: Result files: at most this size on disk, and this much once unpacked.
RESULT_FILE_BYTES = 256 << 20
RESULT_ARRAY_BYTES = 1 << 30
#: Largest URDF read [bytes].
URDF_FILE_BYTES = 64 << 20

#: Feedback gains (:mod:`uaplan.tracking`): the control rate [Hz] and the ticks a gains file holds.
CONTROL_RATE = 100_000.0
GAIN_SAMPLES = 200_000
#: The largest viscous friction coefficient [N s/m or N m s/rad] (``robot.friction``, a URDF's
#: ``<dynamics damping>``): a joint's friction is tens at most; at 1e308 a link's motion is so
#: stiff that its dense re-simulation ran out of its minute (found by the sweep fuzzer).
FRICTION = 1e3
#: A link's mass and inertia factor (``robot.mass_scale``, :func:`uaplan.identify`).
MASS_SCALE = (1e-3, 1e3)
#: Largest run log read by ``uaplan identify`` [bytes].
LOG_FILE_BYTES = 64 << 20
#: Monte-Carlo trials of a closed-loop check (:mod:`uaplan.closed_loop`).
TRIALS = 10_000

#: Sweeps (:mod:`uaplan.sweep`, ``uaplan batch``): most tasks, varied keys, and values of one key
#: (a list, a range's ``num``, random ``samples``); most local worker processes; the largest
#: manifest read back by ``--resume`` [bytes].
SWEEP_TASKS = 10_000
SWEEP_KEYS = 16
SWEEP_VALUES = 10_000
WORKERS = 256
MANIFEST_BYTES = 64 << 20

# obstacles and clearance bounds (uaplan.obstacles, uaplan.collision)
#: Most obstacles in a task.
OBSTACLES = 256
#: Largest coordinate or dimension of an obstacle [m].
WORLD_SIZE = 1e3
#: Largest |roll|, |pitch|, |yaw| of an obstacle [rad].
ANGLE = 100.0
#: Longest obstacle name.
NAME_LENGTH = 100
#: Largest mesh file of an obstacle.
MESH_FILE_BYTES = 64 << 20
#: Most vertices of a mesh (obstacle or robot collision mesh) whose convex hull is taken.
MESH_VERTICES = 1_000_000
#: Most (robot geometry, obstacle or other geometry) pairs of the clearance bounds.
PAIRS = 1024
