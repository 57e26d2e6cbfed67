"""The engine contract: a job in, run records out.

An engine plans with one library build (the ``ompl`` wheel, or our native
extension). One worker process loads one engine, never two: their OMPL
builds share symbol names.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, Callable, Iterator

import numpy as np

from ..errors import UserError
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION, PlanningJob
from ..planning.records import EXACT, INVALID_GOAL, INVALID_START, RunRecord
from ..planning.registry import DEFAULT_PROJECTION, PlannerSpec, Registry
from ..problems.problem import Problem, load_problem
from .vamp import DEFAULT_VAMP_OPTIONS, VampOptions


@dataclass
class Prepared:
    """A loaded problem with the engine's collision world, kept between jobs by a persistent worker.

    ``world`` answers ``contact(q) -> str | None`` (what a state touches);
    ``model`` is whatever else the engine keeps per problem.
    """

    problem: Problem
    world: Any
    start_contact: str | None
    goal_contact: str | None
    model: Any = None


@dataclass(frozen=True)
class SolutionPath:
    """A solved run's waypoints, (N, dof) arrays: the planner's, and the simplified one when the job simplifies."""

    raw: np.ndarray
    simplified: np.ndarray | None = None

    def by_kind(self) -> dict[str, np.ndarray]:
        """``{"raw": ..., "simplified": ...}``, without a simplified path the run does not have."""
        return {"raw": self.raw} if self.simplified is None else {"raw": self.raw, "simplified": self.simplified}


@dataclass(frozen=True)
class PlannedRun:
    """One planning run: its record and, for an exact run of a job with ``paths`` or ``validate_paths``,
    its solution path. The path travels with its record but is no part of it: records are stored,
    paths only go where the job asks (``plan --path``, re-validation)."""

    record: RunRecord
    path: SolutionPath | None = None


class Engine(ABC):
    """Runs planning jobs.

    :meth:`planned_runs` yields one :class:`PlannedRun` per planning run as soon as it
    is finished, so a caller that is killed keeps every finished run; :meth:`run`
    yields just their records. It
    raises :class:`~hyperplan.errors.UserError` for a bad planner or
    parameter before any planning starts, and never for a planner that
    merely fails: that is a record with status ``timeout``/``crash``. A
    problem whose start or goal is in collision yields ``invalid_start`` /
    ``invalid_goal`` records without planning. Subclasses build the world
    (:meth:`_world`) and plan one valid problem (:meth:`_run_problem`).
    """

    name: str = ""
    #: the OMPL release this engine plans with (recorded with every result)
    ompl_version: str = ""

    def __init__(self):
        self._prepared: dict[tuple, Prepared] = {}

    #: whether runs can end after a number of validity checks (PlanningJob.check_rate)
    counts_checks = False

    @abstractmethod
    def registry(self) -> Registry:
        """The planners and parameters this engine offers."""

    def described_registry(self) -> Registry:
        """:meth:`registry` with the parameters' defaults, for ``hyperplan planners``."""
        return self.registry()

    def prepare(self, path: str, representation: str = "mesh",
                resolution: float = DEFAULT_OCTOMAP_RESOLUTION, collision: str = "mesh",
                vamp: VampOptions = DEFAULT_VAMP_OPTIONS) -> Prepared:
        """Load a problem (robot, scene, collision world) once; later jobs reuse it.

        ``collision`` is the robot's model: ``mesh`` or ``spheres``; an engine
        without a sphere model raises :class:`UserError` for ``spheres``.
        ``vamp``: how ``collision: vamp`` pads the scene and checks self-collisions.
        """
        key = (str(path), representation, resolution, collision, vamp if collision == "vamp" else None)
        if key not in self._prepared:
            problem = load_problem(path)
            world, model = self._world(problem, representation, resolution, collision, vamp)
            self._prepared[key] = Prepared(problem, world, world.contact(problem.start),
                                           world.contact(problem.goal), model)
        return self._prepared[key]

    @abstractmethod
    def _world(self, problem: Problem, representation: str, resolution: float,
               collision: str = "mesh", vamp: VampOptions = DEFAULT_VAMP_OPTIONS) -> tuple[Any, Any]:
        """(collision world, per-problem model) of a loaded problem, the robot as ``collision``."""

    def run(self, job: PlanningJob) -> Iterator[RunRecord]:
        """Plan ``job`` and yield its run records in order, problem by problem."""
        for planned in self.planned_runs(job):
            yield planned.record

    def planned_runs(self, job: PlanningJob) -> Iterator[PlannedRun]:
        """Plan ``job`` and yield its runs in order, problem by problem, each record with its path."""
        if job.check_rate and not self.counts_checks:
            raise UserError(f"--deterministic needs the native engine; the {self.name} engine ends runs by "
                            "wall time only")
        spec = self.registry().get(job.planner)
        params = spec.parse_params(job.params)
        for path in job.problems:
            prep = self.prepare(path, job.representation, job.octomap_resolution, job.collision,
                                VampOptions.of(job))
            invalid = invalid_status(prep.start_contact, prep.goal_contact)
            if invalid:
                yield from (PlannedRun(rec) for rec in invalid_records(prep.problem.id, invalid, job))
                continue
            yield from self._run_problem(prep, job, spec, params)

    @abstractmethod
    def _run_problem(self, prep: Prepared, job: PlanningJob, spec: PlannerSpec,
                     params: dict) -> Iterator[PlannedRun]:
        """The runs of one plannable problem (see :func:`schedule_runs` and :func:`finish_record`)."""


def projection_of(spec: PlannerSpec, params: dict) -> str:
    """The projection a planner uses: the configured one, else the default; "" for planners without one."""
    return params.get("projection", DEFAULT_PROJECTION) if spec.projection else ""


def records_costs(job: PlanningJob, spec: PlannerSpec) -> bool:
    """Whether a run records its best cost over time: convergence mode, planners that optimize."""
    return job.mode == "convergence" and spec.optimizing


def finish_record(rec: RunRecord, job: PlanningJob) -> RunRecord:
    """A run's record with the convergence-mode rule applied: an exact run without recorded costs
    holds its own length from the time it was found."""
    if rec.status == EXACT and job.mode == "convergence" and not rec.cost_over_time:
        return dataclasses.replace(rec, cost_over_time=((rec.time, rec.length),))
    return rec


def goal_distance(reported: float | None) -> float | None:
    """The goal distance a run record keeps of what OMPL reported: None for infinite, NaN or negative
    (an approximate solution OMPL could not measure), on both engines."""
    if reported is None or not (math.isfinite(reported) and reported >= 0):
        return None
    return float(reported)


def report_crash(job: PlanningJob, problem: str, message: str) -> None:
    """The line a run that OMPL ended with an exception leaves on stderr; the run's record says ``crash``."""
    print(f"hyperplan: {job.planner} crashed on {problem}: {message}", file=sys.stderr)


def invalid_status(start_contact: str | None, goal_contact: str | None) -> str | None:
    """``invalid_start``/``invalid_goal`` when the start/goal state is in collision, else None."""
    if start_contact is not None:
        return INVALID_START
    if goal_contact is not None:
        return INVALID_GOAL
    return None


def invalid_records(problem: str, status: str, job: PlanningJob) -> Iterator[RunRecord]:
    """What an unplannable problem yields: one record (speed) or ``runs`` records (convergence)."""
    for run in range(job.runs if job.mode == "convergence" else 1):
        yield RunRecord(problem, run, status, 0.0, None, None, None, None, (), 0)


def keeps_paths(job: PlanningJob) -> bool:
    """Whether a job's exact runs carry their solution paths (sent with ``paths``, re-checked with ``validate_paths``)."""
    return job.paths or job.validate_paths


def schedule_runs(job: PlanningJob, one_run: Callable[[int, float, bool], PlannedRun]) -> Iterator[PlannedRun]:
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
        planned = one_run(run, remaining, False)
        rec = planned.record
        # deterministic: the run's time is its checks at the job's rate, and that is what it used
        used += rec.time if job.check_rate else time.perf_counter() - started
        yield planned
        run += 1
        if rec.status != EXACT or used >= job.budget:
            break
