"""The Dask worker's side: bundles unpacked once per worker, a pool of planner subprocesses, the task.

Each Dask worker holds, in the plugin ``hyperplan-planners``, one persistent
``python -m hyperplan.executors.worker`` subprocess per Dask thread that has run a
job; they keep loaded robots and scenes between jobs. A planner that crashes
or hangs ends the job as CRASHED or TIMEOUT as it does locally: the
subprocess dies, the Dask worker does not. A subprocess exits by itself
within a second of its Dask worker dying (it watches its parent), so a
killed worker leaves no planners behind.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path
from typing import Any

from ..errors import UserError
from ..planning.job import PlanningJob
from .bundle import COMPLETE, Bundle, bundle_cache
from .process import WorkerProcess

POOL_PLUGIN = "hyperplan-planners"

# The worker subprocess as started on a Dask worker: ``python -m hyperplan.executors.worker``
# plus a thread that ends the process when its parent (the Dask worker) is gone.
_WATCHED_WORKER = """\
import os, runpy, sys, threading, time
parent = os.getppid()
def _watch():
    while True:
        time.sleep(0.5)
        if os.getppid() != parent:
            os._exit(70)
threading.Thread(target=_watch, daemon=True, name="parent-watch").start()
sys.argv = ["hyperplan.executors.worker", *sys.argv[1:]]
runpy.run_module("hyperplan.executors.worker", run_name="__main__", alter_sys=True)
"""


try:
    from distributed.diagnostics.plugin import WorkerPlugin as _WorkerPluginBase
except ImportError:  # importable without distributed, which only a Dask run needs
    _WorkerPluginBase = object  # type: ignore[assignment,misc]


class BundlePlugin(_WorkerPluginBase):
    """Unpacks one bundle on every worker (now and when it joins)."""

    idempotent = True

    def __init__(self, bundle: Bundle):
        self.bundle = bundle
        self.name = plugin_name(bundle.digest)
        self.path: Path | None = None

    def setup(self, worker=None):
        self.path = self.bundle.unpack(bundle_cache())

    def ensure(self) -> Path:
        if self.path is None or not (self.path / COMPLETE).exists():
            self.setup()
        return self.path


def plugin_name(digest: str) -> str:
    return f"hyperplan-bundle-{digest[:20]}"


class PlannerPool(_WorkerPluginBase):
    """Persistent worker subprocesses of one Dask worker, one per thread in use."""

    idempotent = True
    name = POOL_PLUGIN

    def setup(self, worker=None):
        self._lock = threading.Lock()
        self._free: dict[tuple, list[WorkerProcess]] = {}
        self._all: list[WorkerProcess] = []
        self._address = getattr(worker, "address", "") if worker is not None else ""

    def acquire(self, engine: str, memory_limit_mb: int | None) -> WorkerProcess:
        key = (engine, memory_limit_mb)
        with self._lock:
            free = self._free.setdefault(key, [])
            if free:
                return free.pop()
            cmd = [sys.executable, "-c", _WATCHED_WORKER, "--engine", engine]
            if memory_limit_mb:
                cmd += ["--memory-limit", str(memory_limit_mb)]
            wp = WorkerProcess(engine, memory_limit_mb, name=f"p{len(self._all)}", command=cmd)
            self._all.append(wp)
            return wp

    def release(self, wp: WorkerProcess) -> None:
        with self._lock:
            self._free.setdefault((wp.engine, wp.memory_limit_mb), []).append(wp)

    def teardown(self, worker=None):
        for wp in list(getattr(self, "_all", [])):
            wp.close()


def evaluate(job: dict[str, Any], digest: str, engine: str, memory_limit_mb: int | None):
    """The Dask task: one planning job on this worker's pool.

    Returns ``("outcome", Outcome)`` or ``("user-error", message)`` (a mistake in
    the input: the same on every worker, so not worth a retry).
    """
    from distributed import get_worker
    worker = get_worker()
    bundle = worker.plugins.get(plugin_name(digest))
    if bundle is None:
        raise RuntimeError(f"bundle {digest[:12]} is not on worker {worker.address}")
    pool = worker.plugins.get(POOL_PLUGIN)
    if pool is None:
        raise RuntimeError(f"worker {worker.address} has no {POOL_PLUGIN} plugin")
    root = bundle.ensure()
    job = PlanningJob.from_dict({**job, "problems": [str(root / rel) for rel in job["problems"]]})
    wp = pool.acquire(engine, memory_limit_mb)
    try:
        outcome = wp.run(job)
    except UserError as exc:
        return "user-error", str(exc)
    finally:
        pool.release(wp)
    outcome.worker = f"{worker.address}/{outcome.worker}"
    return "outcome", outcome
