"""Seeds of planning runs: every run's random numbers follow from (run seed, job, problem, run index).

OMPL gives every random number generator (a planner's own, each state
sampler's, the path simplifier's) a seed drawn from one process-wide seed
generator, and ``ompl::RNG::setSeed`` reseeds that generator (both OMPL
1.5.2, Debian's, and the ``ompl`` 2.0.1 wheel; after the first RNG exists
OMPL logs that earlier RNGs keep their streams, which is why the engines
silence that message and make the planner anew). So an engine seeds each run
with :func:`run_seed` and then builds a fresh planner: the run draws the
same samples whenever it is run again, in this process or a new one, and
whatever ran before in a persistent worker does not matter.

What stays nondeterministic: where a run is cut off by its time limit
(``solve(t)`` stops after t seconds of wall-clock time, so on a loaded
machine a run may take more or fewer iterations, and in speed mode the
number of runs in a budget varies); timings themselves; planners that plan
in several threads. A run that ends by finding a solution before its limit
(``plan --once`` on a solvable problem) reproduces exactly: same path
length, same number of collision checks.
"""

from __future__ import annotations

import hashlib

#: OMPL takes seeds in [1, 2**32); we keep them in 31 bits so every binding accepts them
_SEED_RANGE = 2**31 - 1


def run_seed(seed: int, job_id: str, problem: str, run: int) -> int:
    """The OMPL seed (1 .. 2**31-1) of run ``run`` of ``problem`` in job ``job_id`` of a run seeded ``seed``."""
    text = f"{int(seed)}\x1f{job_id}\x1f{problem}\x1f{int(run)}".encode()
    value = int.from_bytes(hashlib.sha256(text).digest()[:8], "little")
    return 1 + value % _SEED_RANGE
