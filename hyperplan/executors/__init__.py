"""Where evaluations run: a pool of local worker processes, or a Dask cluster.

The contract is :class:`~hyperplan.executors.base.Executor`; how an
evaluation can end, and what each ending costs, is in :mod:`hyperplan.status`.
"""

from __future__ import annotations

from .base import Executor
from .dask import DaskExecutor
from .local import LocalExecutor


def make_executor(cfg, workers: int | None = None) -> Executor:
    """The executor a run config asks for (``executor.kind``)."""
    if cfg.executor == "dask":
        return DaskExecutor(cfg.scheduler, engine=cfg.engine, memory_limit_mb=cfg.memory_limit_mb)
    return LocalExecutor(workers or cfg.workers, cfg.engine, cfg.memory_limit_mb)
