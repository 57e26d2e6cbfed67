"""``optimize``: the main loop from config to best configuration.

config -> space (restricted to the engine's planners) -> optimizer (ask) ->
executor (workers plan) -> run records -> loss -> store (every result as it
arrives) -> optimizer (tell). A resumed run replays the stored ask/tell
events into a fresh optimizer, which re-issues the same schedule; jobs that
were asked but never finished are run again, nothing finished is re-run.
"""

from __future__ import annotations

import math
import sys
import time
from typing import Callable

from .config import FINGERPRINT_KEYS, RunConfig, write_run_config
from .config_file import split_config, write_planner_config
from .engines.describe import engine_registry
from .errors import UserError
from .executors.base import Executor
from .optimizers import BOHB, Hyperband, Job, RandomSearch
from .planners import Registry
from .runner import Ask, Scored, executor_for, planning_job, problem_ids, run_jobs
from .status import Status
from .store import open_study
from .store_export import write_csv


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


def make_optimizer(cfg: RunConfig, space):
    if cfg.optimizer == "random":
        return RandomSearch(space, max_budget=cfg.max_budget, n_configs=cfg.n_configs, seed=cfg.seed)
    cls = BOHB if cfg.optimizer == "bohb" else Hyperband
    return cls(space, min_budget=cfg.min_budget, max_budget=cfg.max_budget, eta=cfg.eta,
               n_iterations=cfg.brackets, seed=cfg.seed, **cfg.bohb)


class Progress:
    def __init__(self, total_hint: int | None, stream=sys.stdout):
        self.done = 0
        self.total = total_hint
        self.stream = stream
        self.started = time.monotonic()

    def line(self, job: Job, status: Status, loss, incumbent) -> None:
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


def run_optimization(cfg: RunConfig, *, force_new: bool = False, executor: Executor | None = None,
                     say: Callable[[str], None] = print, max_evaluations: int | None = None) -> dict:
    """Run (or resume) the optimization; returns a summary with the best configuration."""
    registry = engine_registry(cfg.engine)
    space = restricted_space(cfg, registry, say)
    ids = problem_ids(cfg)
    cfg.output.mkdir(parents=True, exist_ok=True)
    store = open_study(cfg.output, cfg.fingerprint_dict(), FINGERPRINT_KEYS, config_file=cfg.file,
                       force_new=force_new)
    write_run_config(cfg)  # what evaluate, report and portfolio read back
    opt = make_optimizer(cfg, space)
    events = store.events()
    opt.replay(events)
    finished_before = sum(1 for e in events if e[0] == "tell")
    rerun = list(opt.pending_jobs())
    if events:
        say(f"resuming {cfg.output}: {finished_before} evaluations done, {len(rerun)} to run again")
    progress = Progress(opt.total_jobs)
    progress.done = finished_before

    def next_ask() -> Ask | None:
        job = rerun.pop(0) if rerun else opt.ask()
        if job is None:
            return None
        return Ask(job.id, job.config, job.budget, planning_job(cfg, job.config, job.budget, job.id), ids,
                   job.iteration, job.bracket, job.rung, tag=job)

    def on_result(done: Scored) -> None:
        opt.tell(done.ask.job_id, done.loss, done.status)
        progress.line(done.ask.tag, done.status, done.loss, opt.incumbent())

    try:
        with executor_for(cfg, executor) as ex:
            run_jobs(cfg, ex, next_ask, on_result, store=store, limit=max_evaluations)
        summary = write_outputs(cfg, store)
    finally:
        store.close()
    summary["finished"] = opt.finished
    return summary


def write_outputs(cfg: RunConfig, store) -> dict:
    """best.yaml (the best configuration at the largest budget) and evaluations.csv."""
    best = store.best()
    csv_path = cfg.output / "evaluations.csv"
    write_csv(store, csv_path)
    summary = {"best": best, "csv": str(csv_path)}
    if best is not None:
        path = cfg.output / "best.yaml"
        write_planner_config(path, best["config"], loss=float(best["loss"]), budget=float(best["budget"]),
                             loss_name=cfg.loss.name, job_id=best["job_id"], source=str(cfg.output))
        summary["best_file"] = str(path)
    return summary
