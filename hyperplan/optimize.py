"""``optimize``: the main loop from config to best configuration.

config -> space (restricted to the engine's planners) -> optimizer (ask) ->
executor (workers plan) -> run records -> loss -> store (every result as it
arrives) -> optimizer (tell). A resumed run replays the stored ask/tell
events into a fresh optimizer, which re-issues the same schedule; jobs that
were asked but never finished are run again, nothing finished is re-run.
"""

from __future__ import annotations

import concurrent.futures as cf
import math
import sys
import time
from pathlib import Path
from typing import Callable

from .config import FINGERPRINT_KEYS, RunConfig
from .config_file import split_config, write_planner_config
from .errors import UserError
from .executors.process import Outcome
from .job import Job as PlanningJob
from .optimizers import BOHB, Hyperband, RandomSearch, Status
from .optimizers.base import Job as OptJob
from .engines.describe import engine_registry
from .planners import Registry
from .store import open_study


def restricted_space(cfg: RunConfig, registry: Registry, say: Callable[[str], None]):
    space = cfg.space
    if "planner" not in space.names:
        raise UserError("the search space has no 'planner' parameter", file=cfg.file, field="space")
    space, removed = space.restrict("planner", registry.names())
    if removed:
        say(f"note: the {registry.engine} engine lacks {', '.join(map(str, removed))}; searching over the rest")
    # every parameter the space can activate must exist for its planner
    planner_param = space.parameters[space.names.index("planner")]
    for planner in planner_param.choices:
        spec = registry.get(planner)
        for p in space.parameters:
            if p.name == "planner" or not _can_be_active(space, p, planner):
                continue
            if p.name not in spec.params:
                raise UserError(f"parameter {p.name!r} is active for {planner}, which has no such parameter "
                                f"(valid: {', '.join(sorted(spec.params)) or 'none'})", file=cfg.file, field="space")
    return space


def _can_be_active(space, param, planner: str) -> bool:
    cond = getattr(param, "active_when", None) or {}
    if "planner" in cond:
        return planner in cond["planner"]
    return True


def make_optimizer(cfg: RunConfig, space, warm_start=None):
    if cfg.optimizer == "random":
        return RandomSearch(space, max_budget=cfg.max_budget, n_configs=cfg.n_configs, seed=cfg.seed)
    if cfg.optimizer == "bohb":
        return BOHB(space, min_budget=cfg.min_budget, max_budget=cfg.max_budget, eta=cfg.eta,
                    n_iterations=cfg.brackets, seed=cfg.seed, warm_start=warm_start, **cfg.bohb)
    return Hyperband(space, min_budget=cfg.min_budget, max_budget=cfg.max_budget, eta=cfg.eta,
                     n_iterations=cfg.brackets, seed=cfg.seed)


def planning_job(cfg: RunConfig, config: dict, budget: float, job_id: str, problems=None) -> PlanningJob:
    planner, params = split_config(dict(config))
    return PlanningJob(problems=list(problems or cfg.problems), planner=planner, params=params,
                       budget=float(budget), mode=cfg.loss.mode, runs=cfg.loss.m or 10,
                       max_runs=cfg.max_runs, engine=cfg.engine, representation=cfg.representation,
                       octomap_resolution=cfg.octomap_resolution, simplify=cfg.loss.name == "D_q",
                       simplify_time=cfg.simplify_time, segment_fraction=cfg.segment_fraction, id=job_id)


def score(cfg: RunConfig, outcome: Outcome, budget: float, problem_ids: list[str]):
    """(status, loss, per-problem losses) of a finished job."""
    if outcome.status != Status.SUCCESS:
        return outcome.status, None, {}
    by_problem = {pid: [] for pid in problem_ids}
    for r in outcome.records:
        by_problem.setdefault(r.problem, []).append(r)
    missing = [pid for pid, recs in by_problem.items() if not recs]
    if missing:
        return Status.CRASHED, None, {}
    loss, per_problem = cfg.loss.evaluate(by_problem, budget)
    return Status.SUCCESS, loss, per_problem


def problem_ids(cfg: RunConfig) -> list[str]:
    from .problem import load_problem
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


class Progress:
    def __init__(self, total_hint: int | None, stream=sys.stdout):
        self.done = 0
        self.total = total_hint
        self.stream = stream
        self.started = time.monotonic()

    def line(self, job: OptJob, status: Status, loss, incumbent) -> None:
        self.done += 1
        planner, params = split_config(dict(job.config))
        short = ", ".join(f"{k}={_fmt(v)}" for k, v in params.items())
        total = f"/{self.total}" if self.total else ""
        inc = (f" | best {incumbent.loss:.4g} @ {incumbent.job.budget:g}s "
               f"{split_config(dict(incumbent.job.config))[0]}") if incumbent else ""
        value = f"{loss:.4g}" if loss is not None and math.isfinite(loss) else status.value
        print(f"[{self.done:4d}{total}] {time.monotonic() - self.started:6.0f}s  it {job.iteration} "
              f"bracket {job.bracket} rung {job.rung}  t={job.budget:g}s  {planner}({short})  "
              f"loss {value}{inc}", file=self.stream, flush=True)


def _fmt(v):
    return f"{v:.3g}" if isinstance(v, float) else str(v)


def run_optimization(cfg: RunConfig, *, force_new: bool = False, executor=None,
                     say: Callable[[str], None] = print, max_evaluations: int | None = None) -> dict:
    """Run (or resume) the optimization; returns a summary with the best configuration."""
    registry = engine_registry(cfg.engine)
    space = restricted_space(cfg, registry, say)
    ids = problem_ids(cfg)
    cfg.output.mkdir(parents=True, exist_ok=True)
    store = open_study(cfg.output, cfg.fingerprint_dict(), FINGERPRINT_KEYS, config_file=cfg.file,
                       force_new=force_new)
    from .evaluate import write_run_config
    write_run_config(cfg)  # run.yaml (paths absolute): what evaluate, report and portfolio read back
    events = store.events()
    warm = None
    if cfg.warm_start:
        from .optimizers.warm_start import warm_start_of_run
        warm = warm_start_of_run(cfg, space, fresh=not events, say=say)
    opt = make_optimizer(cfg, space, warm)
    opt.replay(events)
    finished_before = sum(1 for e in events if e[0] == "tell")
    rerun = list(opt.pending_jobs())
    if events:
        say(f"resuming {cfg.output}: {finished_before} evaluations done, {len(rerun)} to run again")
    total = getattr(opt, "schedule", None)
    progress = Progress(sum(sum(b.n) for b in total) if total and hasattr(total[0], "n") else None)
    progress.done = finished_before
    own_executor = executor is None
    if own_executor:
        from .executors import make_executor
        executor = make_executor(cfg)
    slots = getattr(executor, "slots", cfg.workers)
    running: dict[cf.Future, OptJob] = {}
    evaluations = 0
    try:
        while True:
            while len(running) < slots and (max_evaluations is None or evaluations + len(running) < max_evaluations):
                job = rerun.pop(0) if rerun else opt.ask()
                if job is None:
                    break
                store.log_ask(job.id, dict(job.config), job.budget, job.iteration, job.bracket, job.rung)
                running[executor.submit(planning_job(cfg, job.config, job.budget, job.id))] = job
            if not running:
                break
            done, _ = cf.wait(list(running), return_when=cf.FIRST_COMPLETED)
            for future in done:
                job = running.pop(future)
                outcome: Outcome = future.result()
                status, loss, per_problem = score(cfg, outcome, job.budget, ids)
                store.log_result(job.id, status.value, loss, per_problem,
                                 [r.to_dict() for r in outcome.records], outcome.wall_time, outcome.worker,
                                 {**outcome.timings, "message": outcome.message} if outcome.message else outcome.timings)
                opt.tell(job.id, loss, status)
                evaluations += 1
                progress.line(job, status, loss, opt.incumbent())
    finally:
        if own_executor:
            executor.close()
    summary = write_outputs(cfg, store)
    summary["finished"] = opt.finished
    store.close()
    return summary


def write_outputs(cfg: RunConfig, store) -> dict:
    """best.yaml (the best configuration at the largest budget) and evaluations.csv."""
    best = store.best()
    csv_path = cfg.output / "evaluations.csv"
    store.write_csv(csv_path)
    summary = {"best": best, "csv": str(csv_path)}
    if best is not None:
        path = cfg.output / "best.yaml"
        write_planner_config(path, best["config"], loss=float(best["loss"]), budget=float(best["budget"]),
                             loss_name=cfg.loss.name, job_id=best["job_id"], source=str(cfg.output))
        summary["best_file"] = str(path)
    return summary
