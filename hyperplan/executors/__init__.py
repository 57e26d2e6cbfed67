"""Where evaluations run: a pool of local worker processes, or a Dask cluster.

status        when                                                    cost (loss)
============  ======================================================  =================
SUCCESS       the worker finished the job                             the loss function
TIMEOUT       the job ran past its wall limit; the worker was killed  +inf (worst)
CRASHED       the worker died, hit a bug, or never started (3 tries)  +inf (worst)
MEMOUT        the worker ran out of its memory limit (also at start)  +inf (worst)
============  ======================================================  =================

The store keeps non-SUCCESS evaluations with a NULL loss and the records
that arrived before the end.

The contract is :class:`~hyperplan.executors.base.Executor`; how an
evaluation can end, and what each ending costs, is in :mod:`hyperplan.planning.statuses`.
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:   # the executors load the robot stack (bundles); reading a run config should not
    from .base import Executor


def make_executor(cfg, workers: int | None = None) -> Executor:
    """The executor a run config asks for (``executor.kind``)."""
    if cfg.executor == "dask":
        # here, not at the top: the executors load the robot stack, which reading a run config must not
        from .dask import DaskExecutor
        return DaskExecutor(cfg.scheduler, engine=cfg.engine, memory_limit_mb=cfg.memory_limit_mb)
    # here, not at the top: the executors load the robot stack, which reading a run config must not
    from .local import LocalExecutor, usable_cores
    n = workers or cfg.workers
    cores = usable_cores()
    if n > cores:  # wall-clock losses of workers sharing a core would measure the contention
        print(f"note: {n} workers > {cores} usable core(s): running {cores}", file=sys.stderr)
        n = cores
    return LocalExecutor(n, cfg.engine, cfg.memory_limit_mb)
