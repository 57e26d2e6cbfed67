"""The executor contract: where planning jobs run (local worker processes, a Dask cluster).

An :class:`Executor` takes :class:`~hyperplan.planning.job.PlanningJob` s and gives
back, for each, exactly one :class:`Outcome`:

``submit(job) -> Future[Outcome]``
    Starts the job (or queues it until a slot is free) and returns at once.
    The future resolves exactly once. A planner or worker that crashes,
    hangs past ``job.wall_limit()`` or runs out of memory is an outcome
    (``CRASHED``, ``TIMEOUT``, ``MEMOUT``, with the records that arrived),
    never an exception. The future raises :class:`~hyperplan.errors.UserError`
    for a mistake in the job's input (the same on every worker) and when the
    executor can no longer run anything (e.g. the cluster's scheduler is
    gone); the caller stops, and a resumed run redoes what had no result.
``slots``
    How many jobs run at once (at least 1): what a caller keeps in flight.
``close()``
    Stops the workers; jobs not finished are cancelled. Closing twice is a
    no-op. An executor is also a context manager that closes on exit.

A worker lost mid-job is the executor's business: it either runs the job
again elsewhere (the future still resolves once) or resolves it as
``CRASHED``. A lost worker never hangs the caller.
"""

from __future__ import annotations

import concurrent.futures as cf
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any

from ..planning.job import PlanningJob
from ..planning.records import RunRecord
from ..planning.statuses import Status


@dataclass
class Outcome:
    """How a job ended (:class:`~hyperplan.planning.statuses.Status`), its records, and where it ran."""

    status: Status
    records: list[RunRecord] = field(default_factory=list)
    message: str = ""
    wall_time: float = 0.0
    worker: str = ""
    timings: dict[str, float] = field(default_factory=dict)
    #: (problem, run) -> {"raw": states, "simplified": states}, for jobs with ``paths``
    paths: dict[tuple[str, int], dict] = field(default_factory=dict)
    #: (problem, run) -> the re-validation verdicts (dicts), for jobs with ``validate_paths``
    validations: dict[tuple[str, int], list[dict]] = field(default_factory=dict)
    engine: str = ""          # the engine the worker resolved (native or python); "" if none started
    ompl_version: str = ""

    def details(self) -> dict[str, Any]:
        """What the store keeps beside the records: timings, message, engine and OMPL version."""
        out: dict[str, Any] = dict(self.timings)
        if self.message:
            out["message"] = self.message
        if self.engine:
            out.update(engine=self.engine, ompl_version=self.ompl_version)
        return out


class Executor(ABC):
    """Runs planning jobs; see the module docstring for the contract."""

    @abstractmethod
    def submit(self, job: PlanningJob) -> cf.Future:
        """Start ``job``; the future resolves to its :class:`Outcome`."""

    @property
    @abstractmethod
    def slots(self) -> int:
        """How many jobs can run at once (>= 1)."""

    @abstractmethod
    def close(self) -> None:
        """Stop the workers and cancel unfinished jobs (idempotent)."""

    def __enter__(self) -> "Executor":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
