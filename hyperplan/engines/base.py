"""The engine contract: a job in, run records out.

An engine plans with one library build (the ``ompl`` wheel, or our native
extension). One worker process loads one engine, never two: their OMPL
builds share symbol names.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
import time
from typing import Callable, Iterator

from ..job import Job
from ..planners import Registry
from ..records import EXACT, INVALID_GOAL, INVALID_START, RunRecord


class Engine(ABC):
    """Runs planning jobs.

    :meth:`run` yields one :class:`RunRecord` per planning run as soon as it
    is finished, so a caller that is killed keeps every finished run. It
    raises :class:`~hyperplan.errors.UserError` for a bad planner or
    parameter before any planning starts, and never for a planner that
    merely fails: that is a record with status ``timeout``/``crash``.
    """

    name: str = ""
    #: the OMPL release this engine plans with (recorded with every result)
    ompl_version: str = ""

    @abstractmethod
    def registry(self) -> Registry:
        """The planners and parameters this engine offers."""

    @abstractmethod
    def prepare(self, path: str, representation: str = "mesh", resolution: float = 0.02):
        """Load a problem (robot, scene, checker) and keep it for later jobs."""

    def run(self, job: Job) -> Iterator[RunRecord]:
        """Plan ``job`` and yield its run records in order, problem by problem."""
        spec = self.registry().get(job.planner)
        params = spec.parse_params(job.params)
        for path in job.problems:
            prep = self.prepare(path, job.representation, job.octomap_resolution)
            yield from self._run_problem(prep, job, spec, params)

    @abstractmethod
    def _run_problem(self, prep, job: Job, spec, params: dict) -> Iterator[RunRecord]:
        """The records of one prepared problem (see :func:`schedule_runs`)."""


def invalid_status(start_contact: str | None, goal_contact: str | None) -> str | None:
    """``invalid_start``/``invalid_goal`` when the start/goal state is in collision, else None."""
    if start_contact is not None:
        return INVALID_START
    if goal_contact is not None:
        return INVALID_GOAL
    return None


def invalid_records(problem: str, status: str, job: Job) -> Iterator[RunRecord]:
    """What an unplannable problem yields: one record (speed) or ``runs`` records (convergence)."""
    for run in range(job.runs if job.mode == "convergence" else 1):
        yield RunRecord(problem, run, status, 0.0, None, None, None, None, (), 0)


def schedule_runs(job: Job, one_run: Callable[[int, float, bool], RunRecord]) -> Iterator[RunRecord]:
    """The paper's two modes, for every engine.

    ``one_run(run, time_limit, convergence)`` plans once. Mode ``convergence``:
    ``job.runs`` runs of exactly t/runs. Mode ``speed``: re-plan, each run
    getting the time that is left, until the budget t is used, a run fails
    (the cut-off run, kept last) or ``job.max_runs`` runs were made.
    """
    if job.mode == "convergence":
        limit = job.budget / job.runs
        for run in range(job.runs):
            yield one_run(run, limit, True)
        return
    used, run = 0.0, 0
    while run < job.max_runs:
        remaining = job.budget - used
        if remaining <= 1e-3:
            break
        started = time.perf_counter()
        rec = one_run(run, remaining, False)
        used += time.perf_counter() - started
        yield rec
        run += 1
        if rec.status != EXACT or used >= job.budget:
            break
