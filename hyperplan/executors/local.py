"""A pool of persistent local worker processes (default: one per core)."""

from __future__ import annotations

import concurrent.futures as cf
import os
import queue

from ..planning.job import PlanningJob
from .base import Executor, Outcome
from .process import WorkerProcess


def usable_cores() -> int:
    """The cores this process may run on (its affinity mask, which containers and taskset narrow)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


class LocalExecutor(Executor):
    """Runs planning jobs on ``n`` worker processes that keep problems loaded.

    A worker that crashed or was killed is restarted for its next job.
    """

    def __init__(self, n: int, engine: str = "auto", memory_limit_mb: int | None = None,
                 command: list[str] | None = None):
        self.n = n
        self._free: queue.Queue[WorkerProcess] = queue.Queue()
        self._workers = [WorkerProcess(engine, memory_limit_mb, name=f"w{i}", command=command)
                         for i in range(n)]
        for w in self._workers:
            self._free.put(w)
        self._pool = cf.ThreadPoolExecutor(max_workers=n, thread_name_prefix="hyperplan-worker")

    @property
    def slots(self) -> int:
        return self.n

    def _run(self, job: PlanningJob) -> Outcome:
        worker = self._free.get()
        try:
            return worker.run(job)
        finally:
            self._free.put(worker)

    def submit(self, job: PlanningJob) -> cf.Future:
        return self._pool.submit(self._run, job)

    def close(self) -> None:
        for w in self._workers:
            w.kill()
        self._pool.shutdown(wait=False, cancel_futures=True)
        for w in self._workers:
            w.kill()
