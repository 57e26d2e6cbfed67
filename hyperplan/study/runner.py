"""From configurations to scored evaluations: planning jobs, their scores, and the one job loop.

``optimize``, ``evaluate``, the baseline comparison and ``portfolio`` all
build their jobs with :func:`planning_job`; the first three run them through
:func:`run_jobs` (submit while a slot is free, collect, store, hand back).
"""

from __future__ import annotations

import concurrent.futures as cf
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping

from ..constants import M, VALIDATION_FACTOR
from ..errors import UserError
from ..executors import make_executor
from ..executors.base import Executor, Outcome
from ..planning.job import PlanningJob
from ..planning.statuses import Status
from ..problems.problem import load_problem
from .best_config import split_config
from .config import RunConfig


def planning_job(cfg: RunConfig, config: Mapping[str, Any], budget: float, job_id: str,
                 problems: list[str] | None = None, *, representation: str | None = None,
                 max_runs: int | None = None) -> PlanningJob:
    """The job that evaluates ``config`` at ``budget`` under the run's settings (default: its problems)."""
    planner, params = split_config(dict(config))
    return PlanningJob(problems=list(problems or cfg.problems), planner=planner, params=params,
                       budget=float(budget), mode=cfg.loss.mode, runs=cfg.loss.m or M,
                       max_runs=cfg.max_runs if max_runs is None else max_runs,
                       representation=representation or cfg.representation, collision=cfg.collision,
                       octomap_resolution=cfg.octomap_resolution, simplify=cfg.loss.name == "D_q",
                       simplify_time=cfg.simplify_time, segment_fraction=cfg.segment_fraction, id=job_id,
                       validate_paths=cfg.validate_paths is not None,
                       validation_factor=cfg.validate_paths or VALIDATION_FACTOR, seed=cfg.seed, check_rate=cfg.check_rate,
                       vamp_padding=cfg.vamp.padding,
                       vamp_self_check=cfg.vamp.self_check if isinstance(cfg.vamp.self_check, bool)
                       else list(cfg.vamp.self_check), vamp_lazy=cfg.vamp.lazy)


def score(cfg: RunConfig, outcome: Outcome, budget: float,
          problem_ids: list[str]) -> tuple[Status, float | None, dict[str, float]]:
    """(status, loss, per-problem losses) of a finished job; a problem without records is CRASHED."""
    if outcome.status != Status.SUCCESS:
        return outcome.status, None, {}
    by_problem = {pid: [] for pid in problem_ids}
    for r in outcome.records:
        by_problem.setdefault(r.problem, []).append(r)
    if any(not recs for recs in by_problem.values()):
        return Status.CRASHED, None, {}
    loss, per_problem = cfg.loss.evaluate(by_problem, budget)
    return Status.SUCCESS, loss, per_problem


def problem_ids(cfg: RunConfig) -> list[str]:
    """The ids of the run's problems; they must load, be distinct and use the run's robot."""
    ids = []
    for p in cfg.problems:
        problem = load_problem(p)
        if cfg.robot and str(Path(problem.robot.file).resolve()) != cfg.robot:
            raise UserError(f"problem {p} uses robot {problem.robot.file}, not {cfg.robot}",
                            file=cfg.file, field="robot")
        ids.append(problem.id)
    if len(set(ids)) != len(ids):
        raise UserError(f"two problems share an id: {ids}", file=cfg.file, field="problems")
    return ids


@dataclass(frozen=True)
class Ask:
    """One job for :func:`run_jobs`: what the store logs, what the workers plan, what the caller gets back."""

    job_id: str
    config: Mapping[str, Any]
    budget: float
    job: PlanningJob
    problem_ids: list[str]
    iteration: int | None = None
    bracket: int | None = None
    rung: int | None = None
    tag: Any = None   # the caller's own object (e.g. the optimizer's job), handed back untouched


@dataclass(frozen=True)
class Scored:
    """A finished :class:`Ask` with its status, loss and per-problem losses."""

    ask: Ask
    status: Status
    loss: float | None
    per_problem: dict[str, float]
    outcome: Outcome


def run_jobs(cfg: RunConfig, executor: Executor, next_ask: Callable[[], Ask | None],
             on_result: Callable[[Scored], None], *, store=None, limit: int | None = None) -> int:
    """Keep ``executor.slots`` jobs in flight until ``next_ask`` has none (or ``limit`` finished).

    Each ask is logged in ``store`` before it is submitted and its scored
    result is committed as soon as it arrives, before ``on_result`` sees it.
    ``next_ask`` is called only when a slot is free. Returns how many jobs finished.

    With ``--deterministic`` (``cfg.check_rate``) results are taken in the
    order their jobs were submitted: each ask then sees the same results
    whichever worker finished first, so a model-based optimizer samples the
    same configurations on every run (with the same number of workers).
    """
    slots = executor.slots   # fixed at the start: a cluster's size when the run began
    in_order = cfg.check_rate is not None
    running: dict[cf.Future, Ask] = {}   # in submission order
    finished = 0
    while True:
        while len(running) < slots and (limit is None or finished + len(running) < limit):
            ask = next_ask()
            if ask is None:
                break
            if store is not None:
                store.log_ask(ask.job_id, dict(ask.config), ask.budget, ask.iteration, ask.bracket, ask.rung)
            running[executor.submit(ask.job)] = ask
        if not running:
            return finished
        if in_order:
            oldest = next(iter(running))
            cf.wait([oldest])
            done = [oldest]
        else:
            done, _ = cf.wait(list(running), return_when=cf.FIRST_COMPLETED)
        for future in done:
            ask = running.pop(future)
            outcome: Outcome = future.result()
            status, loss, per_problem = score(cfg, outcome, ask.budget, ask.problem_ids)
            if store is not None:
                store.log_result(ask.job_id, status.value, loss, per_problem,
                                 [r.to_dict() for r in outcome.records], outcome.wall_time, outcome.worker,
                                 outcome.details())
            finished += 1
            on_result(Scored(ask, status, loss, per_problem, outcome))


@contextmanager
def executor_for(cfg: RunConfig, executor: Executor | None = None,
                 workers: int | None = None) -> Iterator[Executor]:
    """``executor`` as it is, or the one the run config asks for (closed on exit)."""
    if executor is not None:
        yield executor
        return
    own = make_executor(cfg, workers)
    try:
        yield own
    finally:
        own.close()
