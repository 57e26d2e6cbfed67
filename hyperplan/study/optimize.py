"""``optimize``: the main loop from config to best configuration.

config -> space (restricted to the engine's planners) -> optimizer (ask) ->
executor (workers plan) -> run records -> loss -> store (every result as it
arrives) -> optimizer (tell). A resumed run replays the stored ask/tell
events into a fresh optimizer, which re-issues the same schedule; jobs that
were asked but never finished are run again, nothing finished is re-run.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from typing import Callable

from ..engines.describe import engine_info, engine_registry
from ..engines.vamp_check import require_vamp
from ..errors import UserError
from ..executors.base import Executor
from ..executors.dask_address import probe_scheduler
from ..executors.local import usable_cores
from ..executors.process import check_worker_starts
from ..fsio import writable_dir
from ..optimizers import BOHB, Hyperband, Job, RandomSearch
from ..optimizers.base import is_repeat
from ..optimizers.incumbent import config_key, incumbent_of_rows, same_budget
from ..optimizers.warm_start import warm_start_of_run
from ..planning.catalog import slices_on_wheel
from ..planning.records import EXACT, INVALID_PATH
from ..planning.registry import Registry
from ..planning.statuses import Status
from ..problems.check import require_valid
from ..storage.export import write_csv
from ..storage.store import open_study
from .best_config import split_config, write_planner_config
from .config import FINGERPRINT_KEYS, RunConfig, write_run_config
from .progress import LiveProgress
from .runner import Ask, Scored, executor_for, planning_job, problem_ids, run_jobs


def restricted_space(cfg: RunConfig, registry: Registry, say: Callable[[str], None]):
    space = cfg.space
    if "planner" not in space.names:
        raise UserError("the search space has no 'planner' parameter", file=cfg.file, field="space")
    try:
        space, removed = space.restrict("planner", [n for n in registry.names() if n not in _unreadable(cfg, registry)])
    except UserError as exc:
        raise UserError(f"the {registry.engine} engine has none of this space's planners: {exc.detail}",
                        file=cfg.space_file or cfg.file,
                        field="parameters.planner" if cfg.space_file else "space.parameters.planner") from None
    for line in space_warnings(cfg, registry, removed):
        say(line)
    if cfg.check_rate:
        # threads race for the work: their check counts, so their losses, differ from run to run
        threaded = [n for n in registry.names() if registry.get(n).multithreaded]
        single = [n for n in registry.names() if n not in threaded]
        try:
            space, dropped = space.restrict("planner", single)
        except UserError:
            raise UserError("--deterministic: every planner of the space plans in several threads (so its work "
                            "varies from run to run)", file=cfg.space_file or cfg.file, field="parameters.planner"
                            if cfg.space_file else "space.parameters.planner") from None
        if dropped:
            say(f"note: --deterministic leaves out {', '.join(map(str, dropped))}, which plan(s) in several "
                "threads (their work varies from run to run); searching over the rest")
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


def space_warnings(cfg: RunConfig, registry: Registry, removed: list) -> list[str]:
    """What the chosen engine takes away from the run: said first, and kept in the store for report.md."""
    out = []
    lacking = [str(c) for c in removed if c not in registry]
    if lacking:
        total = len(cfg.space.parameters[cfg.space.names.index("planner")].choices)
        out.append(f"warning: the {registry.engine} engine lacks {len(lacking)} of the space's {total} planners "
                   f"({', '.join(lacking)}); searching over the rest")
    unreadable = [str(c) for c in removed if str(c) in _unreadable(cfg, registry)]
    if unreadable:
        out.append(f"warning: {cfg.loss.name} on the python engine leaves out {', '.join(unreadable)}: the wheel's "
                   "planner crashes when solve() resumes, so its best cost over time cannot be read")
    if cfg.loss.name == "C_q" and registry.engine == "python":
        out.append("warning: C_q on the python engine: its best cost over time is read between slices of "
                   "solve() (each planner checked to resume where it stopped), so an improvement is timed to "
                   "within its slice; the native engine reads the cost through OMPL's callback (engine: native)")
    return out


def unavailable_planners(cfg: RunConfig, registry: Registry) -> list:
    """The space's planners the engine lacks (or cannot plan in the loss's mode with), in declared order."""
    unreadable = _unreadable(cfg, registry)
    return [c for c in cfg.space.parameters[cfg.space.names.index("planner")].choices
            if c not in registry or c in unreadable]


def _unreadable(cfg: RunConfig, registry: Registry) -> set[str]:
    """The planners whose best cost over time the engine cannot read, when the loss needs it."""
    if cfg.loss.mode != "convergence" or registry.engine != "python":
        return set()
    return {n for n in registry.names() if registry.get(n).optimizing and not slices_on_wheel(n)}


def _can_be_active(space, param, planner: str) -> bool:
    cond = getattr(param, "active_when", None) or {}
    if "planner" in cond:
        return planner in cond["planner"]
    return True


def make_optimizer(cfg: RunConfig, space, warm_start=None):
    if cfg.optimizer == "random":
        return RandomSearch(space, max_budget=cfg.max_budget, n_configs=cfg.n_configs, seed=cfg.seed,
                            confirm=cfg.confirm)
    if cfg.optimizer == "bohb":
        return BOHB(space, min_budget=cfg.min_budget, max_budget=cfg.max_budget, eta=cfg.eta,
                    n_iterations=cfg.brackets, seed=cfg.seed, warm_start=warm_start, confirm=cfg.confirm,
                    **cfg.bohb)
    return Hyperband(space, min_budget=cfg.min_budget, max_budget=cfg.max_budget, eta=cfg.eta,
                     n_iterations=cfg.brackets, seed=cfg.seed, confirm=cfg.confirm)


class Progress:
    """One line per evaluation, and a live bar on a terminal (:class:`~hyperplan.study.progress.LiveProgress`)."""

    def __init__(self, total_hint: int | None, stream=None, work: float | None = None, work_done: float = 0.0,
                 done: int = 0, repeats: int = 0):
        self.done = done
        self.repeats = repeats      # confirmation repeats: on top of the schedule's total_hint
        self.total = total_hint
        self.stream = stream if stream is not None else sys.stdout
        self.started = time.monotonic()
        self.live = LiveProgress("optimize", total=work, done=work_done, jobs=total_hint, jobs_done=done,
                                 stream=self.stream)

    def line(self, job: Job, status: Status, loss, incumbent) -> None:
        repeat = is_repeat(job.id)
        self.done += not repeat
        self.repeats += repeat
        planner, params = split_config(dict(job.config))
        short = ", ".join(f"{k}={_fmt(v)}" for k, v in params.items())
        total = (f"/{self.total}" if self.total else "") + (f" +{self.repeats}r" if self.repeats else "")
        inc = (f" | best {incumbent.loss:.4g} @ {incumbent.job.budget:g}s "
               f"{split_config(dict(incumbent.job.config))[0]}") if incumbent else ""
        value = f"{loss:.4g}" if loss is not None and math.isfinite(loss) else status.value
        best = (f"{incumbent.loss:.4g} {split_config(dict(incumbent.job.config))[0]} @ {incumbent.job.budget:g}s"
                if incumbent else None)
        self.live.finished(job.budget, f"[{self.done:4d}{total}] {time.monotonic() - self.started:6.0f}s  "
                           f"it {job.iteration} bracket {job.bracket} rung {job.rung}"
                           f"{' repeat' if repeat else ''}  t={job.budget:g}s  "
                           f"{planner}({short})  loss {value}{inc}", best)


def _fmt(v):
    return f"{v:.3g}" if isinstance(v, float) else str(v)


def banner(cfg: RunConfig) -> str:
    """The line that says what a run is; printed once its checks passed (so DIR exists)."""
    where = f"Dask at {cfg.scheduler}" if cfg.executor == "dask" else f"{cfg.workers} worker(s)"
    clock = f", deterministic (time = checks at {cfg.check_rate:g}/s)" if cfg.check_rate else ""
    return (f"optimizing {len(cfg.problems)} problem(s) with {cfg.optimizer}, loss {cfg.loss.name}, "
            f"budgets {cfg.min_budget:g}..{cfg.max_budget:g} s (eta {cfg.eta}){clock}, {where}, output {cfg.output}")


def check_optimizer_settings(cfg: RunConfig, space) -> None:
    """Build the optimizer once, so a bad BOHB setting is refused before the store is written."""
    try:
        make_optimizer(cfg, space)
    except UserError as exc:
        if exc.file:
            raise
        field = exc.field if exc.field in ("min_budget", "max_budget", "eta") else f"optimizer.{exc.field}"
        raise UserError(exc.detail, file=cfg.file, field=field) from None


def capped_workers(cfg: RunConfig, say: Callable[[str], None]) -> RunConfig:
    """``cfg`` with at most one local worker per usable core, and a note when that lowered it.

    Why: losses are wall-clock times; workers that share a core each plan
    slower, so an oversubscribed run scores planners by contention.
    """
    cores = usable_cores()
    if cfg.workers <= cores:
        return cfg
    say(f"note: workers {cfg.workers} > {cores} usable core(s): running {cores}, since wall-clock "
        "losses of workers sharing a core would measure the contention, not the planner")
    return dataclasses.replace(cfg, workers=cores)


def run_optimization(cfg: RunConfig, *, force_new: bool = False, executor: Executor | None = None,
                     say: Callable[[str], None] = print, max_evaluations: int | None = None) -> dict:
    """Run (or resume) the optimization; returns a summary with the best configuration."""
    registry = engine_registry(cfg.engine)
    if cfg.check_rate and registry.engine != "native":
        raise UserError(f"needs the native engine (engine {cfg.engine} is the {registry.engine} engine, which "
                        "ends runs by wall time only)", file=cfg.file, field="deterministic")
    space = restricted_space(cfg, registry, say)
    ids = problem_ids(cfg)
    require_valid(cfg.problems)  # an unplannable start or goal stops the run before anything is written
    check_optimizer_settings(cfg, space)
    if cfg.collision == "vamp":
        require_vamp(cfg.engine, cfg.problems, cfg.representation, file=cfg.file)
    if executor is None and cfg.executor == "local":
        check_worker_starts(cfg.engine, cfg.memory_limit_mb, file=cfg.file)
        cfg = capped_workers(cfg, say)
    if executor is None and cfg.executor == "dask":
        probe_scheduler(cfg.scheduler)  # a refused connection is known now, not after writing the store
    writable_dir(cfg.output)
    engine = engine_info(cfg.engine)
    # what the engine took away, for report.md: outside the fingerprint, as the engine that decides it
    # is checked on resume below
    missing = unavailable_planners(cfg, registry)
    dropped = {"planners_unavailable": [str(c) for c in missing], "warnings": space_warnings(cfg, registry, missing)}
    store = open_study(cfg.output, {**cfg.fingerprint_dict(), **engine, **dropped}, FINGERPRINT_KEYS,
                       config_file=cfg.file, force_new=force_new, holder="optimize")
    stored = {k: store.config.get(k) for k in engine}
    if stored.get("engine_resolved") and stored != engine:
        store.close()
        raise UserError(f"the run in {cfg.output} was made with the {stored['engine_resolved']} engine "
                        f"(OMPL {stored['ompl_version']}), engine {cfg.engine} is now the {engine['engine_resolved']} "
                        f"engine (OMPL {engine['ompl_version']}): results would mix engines; use a new output "
                        "directory or --force-new", file=cfg.file, field="engine")
    say(banner(cfg))
    write_run_config(cfg)  # what evaluate, report and portfolio read back
    events = store.events()
    warm = None
    if cfg.warm_start:
        warm = warm_start_of_run(cfg, space, fresh=not events, say=say)
    opt = make_optimizer(cfg, space, warm)
    opt.replay(events)
    told = [e[1] for e in events if e[0] == "tell"]
    repeats_before = sum(map(is_repeat, told))
    finished_before = len(told) - repeats_before
    rerun = list(opt.pending_jobs())
    if events:
        say(f"resuming {cfg.output}: {finished_before} evaluations done, {len(rerun)} to run again")
    progress = Progress(opt.total_jobs, done=finished_before, repeats=repeats_before, work=opt.total_budget,
                        work_done=sum(r["budget"] for r in store.results(include_records=False)))

    def next_ask() -> Ask | None:
        job = rerun.pop(0) if rerun else opt.ask()
        if job is None:
            return None
        progress.live.submitted()
        return Ask(job.id, job.config, job.budget, planning_job(cfg, job.config, job.budget, job.id), ids,
                   job.iteration, job.bracket, job.rung, tag=job)

    def on_result(done: Scored) -> None:
        opt.tell(done.ask.job_id, done.loss, done.status)
        pick = opt.incumbent_estimate()
        # the incumbent at its mean over its evaluations there (confirmation repeats included)
        inc = dataclasses.replace(pick[0], loss=pick[1]) if pick else None
        progress.line(done.ask.tag, done.status, done.loss, inc)

    try:
        with progress.live, executor_for(cfg, executor) as ex:
            run_jobs(cfg, ex, next_ask, on_result, store=store, limit=max_evaluations)
        summary = write_outputs(cfg, store)
        if summary["best"] is not None:
            summary["origin"] = winner_origin(opt, summary["best"], cfg.confirm)
        if cfg.validate_paths is not None:
            summary["validation"] = validation_counts(store)
    finally:
        store.close()
    summary["finished"] = opt.finished
    return summary


def winner_origin(opt, best: dict, confirm: int) -> dict:
    """Where the winner came from: proposed by the model (BOHB, or a warm start's best) or sampled
    uniformly, and the best uniformly sampled configuration at the winner's budget by the same
    incumbent rule, to tell what the model added over random search within this run."""
    results = opt.results
    first = {}
    for r in results:
        first.setdefault(config_key(r.job.config), r.job)
    job = first.get(config_key(best["config"]))
    rows = [{"job_id": r.job.id, "config": dict(r.job.config), "budget": r.job.budget, "loss": r.loss,
             "status": r.status.value} for r in results
            if not first[config_key(r.job.config)].model_based and same_budget(r.job.budget, best["budget"])]
    pick = incumbent_of_rows(rows, confirm)
    by_id = {r["job_id"]: r for r in rows}
    return {"model_based": bool(job.model_based) if job else None,
            "first_config": bool(job and job.iteration == 0 and job.config_index == 0),
            "configs": len(first), "model_configs": sum(j.model_based for j in first.values()),
            "best_random": None if pick is None else {"config": by_id[pick[0]]["config"], "loss": pick[1],
                                                       "evaluations": pick[2]}}


def validation_counts(store) -> dict[str, int]:
    """Over every stored run: solutions re-validated (exact + invalid_path) and how many were invalid."""
    statuses = [r["status"] for res in store.results() for r in (res.get("records") or [])]
    invalid = statuses.count(INVALID_PATH)
    return {"solutions": statuses.count(EXACT) + invalid, "invalid_paths": invalid}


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
