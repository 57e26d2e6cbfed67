"""Where evaluations run: a pool of local worker processes, or a Dask cluster.

Every evaluation ends with a status and, for the optimizer, a cost:

============  ======================================================  =================
status        when                                                    cost (loss)
============  ======================================================  =================
SUCCESS       the worker finished the job                             the loss function
TIMEOUT       the job ran past its wall limit; the worker was killed  +inf (worst)
CRASHED       the worker died, hit a bug, or never started (3 tries)  +inf (worst)
MEMOUT        the worker ran out of its memory limit (also at start)  +inf (worst)
============  ======================================================  =================

The store keeps non-SUCCESS evaluations with a NULL loss and the records
that arrived before the end.
"""


def make_executor(cfg, workers: int | None = None):
    """The executor a run config asks for (``executor.kind``)."""
    if cfg.executor == "dask":
        from .dask import DaskExecutor
        return DaskExecutor(cfg.scheduler, engine=cfg.engine, memory_limit_mb=cfg.memory_limit_mb)
    from .local import LocalExecutor
    return LocalExecutor(workers or cfg.workers, cfg.engine, cfg.memory_limit_mb)
