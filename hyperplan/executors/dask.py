"""Evaluations on a Dask cluster (``executor: {kind: dask, scheduler: tcp://host:8786}``).

The optimizer, its SQLite store and the config stay on the machine that runs
``hyperplan optimize``; only planning jobs travel, with the files they need
as a :mod:`bundle <hyperplan.executors.bundle>` sent once per set of
problems as a worker plugin (each worker unpacks it once into
``$HYPERPLAN_CACHE/bundles/<hash>``). Jobs run on the workers' planner pools
(:mod:`hyperplan.executors.dask_worker`).

``engine: auto`` is resolved on the machine running ``optimize`` and the
workers are told the result, so every evaluation of a run plans with the
engine its search space was restricted to; a node that lacks it fails the
job loudly. Every node needs the same hyperplan, ``dask`` and
``distributed`` versions.

A worker lost mid-evaluation: the scheduler reschedules its jobs on other
workers (up to ``distributed.scheduler.allowed-failures`` deaths per job). A
job whose Dask future still ends in ``KilledWorker`` or is lost is submitted
again under a new key, up to ``resubmits`` times, then ends as CRASHED; an
exception raised inside the task is retried ``retries`` times by Dask.
Either way each ``submit`` resolves exactly once. When the connection to the
scheduler is lost, the running jobs' futures raise
:class:`~hyperplan.errors.UserError`: the run stops and can be resumed.
"""

from __future__ import annotations

import concurrent.futures as cf
import threading
import uuid

from ..engines.describe import resolve_engine
from ..errors import UserError
from ..planning.job import PlanningJob
from ..planning.statuses import Status
from .base import Executor, Outcome
from .bundle import Bundle, lexical, make_bundle
from .dask_address import probe_scheduler
from .dask_worker import POOL_PLUGIN, BundlePlugin, PlannerPool, evaluate, plugin_name


class DaskExecutor(Executor):
    """Runs planning jobs on the workers of a Dask scheduler (see the module docstring).

    ``retries``: Dask retries of a task that raised; ``resubmits``: new
    submissions of a job whose worker was lost (``KilledWorker``, lost
    future) before it ends as CRASHED.
    """

    def __init__(self, scheduler_address: str | None, engine: str = "auto",
                 memory_limit_mb: int | None = None, *, retries: int = 2, resubmits: int = 3,
                 connect_timeout: float = 30.0, worker_timeout: float = 120.0):
        try:
            from distributed import Client
        except ImportError:
            raise UserError("executor: dask needs the packages dask and distributed "
                            "(pip install dask distributed)") from None
        if not scheduler_address:
            raise UserError("executor: dask needs the scheduler's address, e.g. tcp://host:8786")
        probe_scheduler(scheduler_address)  # a bad address or a refused connection: known now, not in 30 s
        self.address = scheduler_address
        self.engine = resolve_engine(engine)
        self.memory_limit_mb = memory_limit_mb
        self.retries = retries
        self.resubmits = resubmits
        try:
            self.client = Client(scheduler_address, timeout=connect_timeout, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise UserError(f"could not reach the Dask scheduler at {scheduler_address}: {exc}") from None
        self._closed = False
        try:
            try:
                self.client.wait_for_workers(1, timeout=worker_timeout)
            except TimeoutError:
                raise UserError(f"no Dask worker joined the scheduler at {scheduler_address} within "
                                f"{worker_timeout:g} s (start `dask worker {scheduler_address}` on the nodes)"
                                ) from None
            self.client.register_plugin(PlannerPool(), name=POOL_PLUGIN)
            self._initial_slots = self._threads()
        except BaseException:
            self.client.close()
            raise
        self._bundles: dict[tuple[str, ...], Bundle] = {}
        self._bundle_lock = threading.Lock()
        self._pool = cf.ThreadPoolExecutor(max_workers=max(16, 2 * self._initial_slots),
                                           thread_name_prefix="hyperplan-dask")

    # -- cluster -----------------------------------------------------------------
    def _threads(self) -> int:
        return sum(self.client.nthreads().values())

    @property
    def slots(self) -> int:
        """Threads of the workers connected now (at start if none are); at least 1."""
        try:
            live = self._threads()
        except Exception:  # noqa: BLE001 - a lost scheduler shows up in the jobs, not here
            live = 0
        return max(1, live or self._initial_slots)

    def bundle(self, problems: list[str]) -> Bundle:
        """The bundle of ``problems``, made and sent to the workers on first use."""
        key = tuple(str(lexical(p)) for p in problems)
        with self._bundle_lock:
            b = self._bundles.get(key)
            if b is None:
                b = make_bundle(list(problems))
                self.client.register_plugin(BundlePlugin(b), name=plugin_name(b.digest))
                self._bundles[key] = b
            return b

    # -- jobs ----------------------------------------------------------------------
    def submit(self, job: PlanningJob) -> cf.Future:
        return self._pool.submit(self._run, job)

    def _run(self, job: PlanningJob) -> Outcome:
        from distributed.scheduler import KilledWorker
        bundle = self.bundle(job.problems)
        payload = {**job.to_dict(), "problems": list(bundle.problems)}
        lost: list[str] = []
        for _ in range(self.resubmits + 1):
            if self._closed:
                raise cf.CancelledError()
            key = f"hyperplan-{job.id or 'job'}-{uuid.uuid4().hex[:12]}"
            fut = self.client.submit(evaluate, payload, bundle.digest, self.engine, self.memory_limit_mb,
                                     key=key, pure=False, retries=self.retries)
            try:
                kind, value = fut.result()
            except KilledWorker as exc:
                lost.append(f"KilledWorker: {exc}")
                continue
            except cf.CancelledError as exc:
                if self._closed:
                    raise
                if self.client.status != "running":
                    raise UserError(f"lost the connection to the Dask scheduler at {self.address}; "
                                    f"finished evaluations are stored: run again to resume") from None
                lost.append(f"lost future: {exc}")
                continue
            finally:
                fut.release()
            if kind == "user-error":
                raise UserError(value)
            outcome: Outcome = value
            if lost:
                outcome.timings = {**outcome.timings, "dask_resubmits": float(len(lost))}
            return outcome
        return Outcome(Status.CRASHED, message=f"Dask workers were lost {len(lost)} times while running "
                                               f"this job: {' | '.join(lost)}")

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._pool.shutdown(wait=False, cancel_futures=True)
        self.client.close()
