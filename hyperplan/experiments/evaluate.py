"""``hyperplan evaluate``: the paper's Table I row for an optimized configuration.

The optimized configuration and the baseline (default
:func:`~hyperplan.study.baseline.default_baseline`: OMPL's default RRTConnect for
L_q and D_q, default RRT* for C_q) are evaluated at the test budget ``t``
(the time per problem of every test job; default: the run config's
``test_budget``, else its largest budget; the 2021 code tested at 120 s for
speed, 300 s for convergence) on the training problems, their octomap version,
and optionally the rest of the class and the other classes (one column each,
:data:`~hyperplan.experiments.tables.COLUMNS`). Each (configuration, representation,
problem) is one job, committed to ``<run>/evaluate/hyperplan.sqlite`` as it
arrives, so a killed evaluate re-runs only what has no result. The columns,
job ids and the N/A rule are described in ``docs/evaluate.md``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable

from ..engines.describe import resolve_engine
from ..engines.vamp import DEFAULT_VAMP_OPTIONS, VampOptions
from ..engines.vamp_check import require_vamp
from ..errors import UserError
from ..executors.base import Executor
from ..fsio import writable_dir
from ..planning.statuses import Status
from ..problems.problem import load_problem
from ..problems.sets import across_class_problems, first_per_class, within_class_problems
from ..storage.store import open_study
from ..study.baseline import default_baseline
from ..study.best_config import config_hash
from ..study.config import RunConfig
from ..study.progress import LiveProgress
from ..study.runner import Ask, Scored, executor_for, planning_job, problem_ids, run_jobs
from .tables import COLUMNS, NA_THRESHOLD, Column, Evaluation

EVAL_DIR = "evaluate"
#: the parts of the run config an evaluation store is tied to
EVAL_FINGERPRINT = ["loss", "engine", "max_runs", "simplify_time", "segment_fraction"]


# ----------------------------------------------------------------------------- the evaluation
@dataclass
class EvalJob:
    job_id: str
    config_name: str
    config: dict[str, Any]
    representation: str
    problem: str


def evaluation_job_id(name: str, config: dict, representation: str, resolution: float, budget: float,
                      problem: str, collision: str = "mesh", vamp: VampOptions | None = None) -> str:
    """The store id of one evaluate job: configuration, problem variant, robot model, budget, problem.

    A ``collision: vamp`` job names VAMP's padding and self check when they are not the defaults,
    and ``lazy`` when its self check is lazy, so an evaluation with other options never takes a
    stored one's losses as its own: the ids without ``lazy`` are those of the stores made before
    the lazy self check, whose default was the self check on every state."""
    rep = representation if representation == "mesh" else f"octomap@{resolution:g}"
    if collision != "mesh":  # robot model; mesh ids stay as they were, so older stores resume
        rep += f"+{collision}"
    if collision == "vamp":
        vamp = vamp or DEFAULT_VAMP_OPTIONS
        parts = []
        if (vamp.padding, vamp.self_check) != (DEFAULT_VAMP_OPTIONS.padding, DEFAULT_VAMP_OPTIONS.self_check):
            own = vamp.self_check if isinstance(vamp.self_check, bool) else "+".join(vamp.self_check)
            parts += [f"padding={vamp.padding:g}", f"self_check={own}"]
        if vamp.checks_lazily():
            parts.append("lazy")
        if parts:
            rep += "(" + ",".join(parts) + ")"
    return f"{name}:{config_hash(config)}|{rep}|t={budget:g}|{problem}"


def job_representation(job_id: str) -> str:
    """The variant of an evaluate job's problem: ``octomap@<resolution>`` for its octomap version,
    ``+spheres`` appended for the robot as spheres (``mesh+spheres``); ``""`` for meshes."""
    parts = job_id.split("|")
    return parts[1] if len(parts) == 4 and parts[1] != "mesh" else ""


def plan_jobs(cfg: RunConfig, configs: dict[str, dict], columns: list[Column], budget: float) -> list[EvalJob]:
    jobs: dict[str, EvalJob] = {}
    for col in columns:
        config = configs[col.config_name]
        for p in col.problems:
            jid = evaluation_job_id(col.config_name, config, col.representation, cfg.octomap_resolution,
                                    budget, p, cfg.collision, cfg.vamp)
            jobs.setdefault(jid, EvalJob(jid, col.config_name, config, col.representation, p))
    return list(jobs.values())


def _default_label(cfg: RunConfig) -> str:
    folders = list(dict.fromkeys(Path(p).resolve().parent.name for p in cfg.problems))
    if folders and all(f not in ("problems", "scenes") for f in folders):
        return "/".join(folders)
    return Path(cfg.output).name


def evaluate(cfg: RunConfig, config: dict[str, Any], *, budget: float | None = None,
             within_class: bool = False, across_classes: bool = False,
             generated_root: str | Path | None = None, across_per_class: int | None = None,
             octomap: bool = True,
             baseline: dict[str, Any] | None = None, store_dir: str | Path | None = None,
             na_threshold: float = NA_THRESHOLD, label: str | None = None, force_new: bool = False,
             executor: Executor | None = None, say: Callable[[str], None] = print,
             max_jobs: int | None = None) -> Evaluation:
    """Evaluate ``config`` and the baseline on the Table I sets; resumable (see the module doc)."""
    if budget is None:
        budget = cfg.test_budget if cfg.test_budget is not None else cfg.max_budget
    budget = float(budget)
    if not (budget > 0) or not math.isfinite(budget):
        raise UserError(f"--time: expected a positive number of seconds, got {budget!r}")
    if not (na_threshold > 0):
        raise UserError(f"--na-threshold: expected a positive loss, got {na_threshold!r}")
    problem_ids(cfg)   # the training problems load and share the robot
    cfg = replace(cfg, engine=resolve_engine(cfg.engine))
    training = [str(Path(p).resolve()) for p in cfg.problems]
    sets = {"training": training}
    sets["within"] = within_class_problems(cfg) if within_class else []
    sets["across"] = across_class_problems(cfg, generated_root) if across_classes else []
    if across_per_class is not None:
        sets["across"] = first_per_class(sets["across"], across_per_class)
    wanted = {"within": within_class, "across": across_classes}
    columns = []
    for title, name, rep, pset in COLUMNS:
        if rep == "octomap" and not octomap:
            continue
        if pset in wanted and not wanted[pset]:
            continue
        columns.append(Column(title, name, rep, pset, list(sets[pset])))
    configs = {"optimized": dict(config), "baseline": dict(baseline or default_baseline(cfg.loss.name))}
    jobs = plan_jobs(cfg, configs, columns, budget)
    if cfg.collision == "vamp":  # before the store is opened
        for rep in sorted({c.representation for c in columns}):
            require_vamp(cfg.engine, sorted({p for c in columns if c.representation == rep for p in c.problems}),
                         rep, file=cfg.file)

    store_dir = Path(store_dir) if store_dir is not None else Path(cfg.output) / EVAL_DIR
    writable_dir(store_dir, "evaluation directory")
    fp = {k: v for k, v in cfg.fingerprint_dict().items() if k in EVAL_FINGERPRINT}
    fp["kind"] = "evaluate"
    store = open_study(store_dir, fp, None, config_file=str(store_dir), force_new=force_new,
                       holder="evaluate")
    started = time.monotonic()
    try:
        done = {r["job_id"] for r in store.results(include_records=False)}
        todo = [j for j in jobs if j.job_id not in done]
        reused = len(jobs) - len(todo)
        if reused:
            say(f"resuming {store_dir}: {reused} of {len(jobs)} jobs done, {len(todo)} to run")
        else:
            say(f"evaluating {len(jobs)} jobs (configuration x representation x problem) at t = {budget:g} s")
        if max_jobs is not None:
            todo = todo[:max_jobs]
        ran = _run_jobs(cfg, store, todo, budget, executor, say)
        evaluation = Evaluation(label or _default_label(cfg), dict(config), budget, cfg.loss.name,
                                columns, float(na_threshold), store_dir, cfg.engine, collision=cfg.collision,
                                jobs_run=ran, jobs_reused=reused, baseline=dict(configs["baseline"]))
        _fill_columns(cfg, store, evaluation, configs)
    finally:
        store.close()
    evaluation.wall_time = time.monotonic() - started
    return evaluation


def _run_jobs(cfg: RunConfig, store, todo: list[EvalJob], budget: float, executor: Executor | None,
              say: Callable[[str], None]) -> int:
    if not todo:
        return 0
    pending = list(todo)
    t0 = time.monotonic()
    n = [0]
    live = LiveProgress("evaluate", total=len(todo) * budget, jobs=len(todo))

    def next_ask() -> Ask | None:
        if not pending:
            return None
        job = pending.pop(0)
        pj = planning_job(cfg, job.config, budget, job.job_id, problems=[job.problem],
                          representation=job.representation)
        live.submitted()
        return Ask(job.job_id, job.config, budget, pj, [load_problem(job.problem).id], tag=job)

    def on_result(done: Scored) -> None:
        n[0] += 1
        job = done.ask.tag
        value = f"{done.loss:.4g}" if done.loss is not None else done.status.value
        say(f"[{n[0]:4d}/{len(todo)}] {time.monotonic() - t0:6.0f}s  {job.config_name:9s} "
            f"{job.representation:7s} {done.ask.problem_ids[0]}: {value}")
        live.finished(budget)

    with live, executor_for(cfg, executor, workers=min(cfg.workers, len(todo))) as ex:
        return run_jobs(cfg, ex, next_ask, on_result, store=store)


def _fill_columns(cfg, store, evaluation: Evaluation, configs) -> None:
    results = {r["job_id"]: r for r in store.results(include_records=True)}
    for col in evaluation.columns:
        if not col.problems:
            col.loss = None
            continue
        config = configs[col.config_name]
        per: dict[str, float] = {}
        for p in col.problems:
            jid = evaluation_job_id(col.config_name, config, col.representation, cfg.octomap_resolution,
                                    evaluation.budget, p, cfg.collision, cfg.vamp)
            r = results.get(jid)
            pid = load_problem(p).id
            if r is None:
                col.missing += 1
                continue
            if r["status"] != Status.SUCCESS.value:
                col.failed.append(pid)
                continue
            recs = r["records"] or []
            if any(rec.get("status") in ("invalid_start", "invalid_goal") for rec in recs):
                col.invalid.append(pid)
            statuses = [rec.get("status") for rec in r["records"] or []]
            col.invalid_paths += statuses.count("invalid_path")
            col.solutions += statuses.count("exact") + statuses.count("invalid_path")
            col.runs += len(recs)
            solved = sum(rec.get("status") == "exact" for rec in recs)
            col.runs_solved += solved
            col.problems_solved += solved > 0
            key = pid if pid not in per else f"{pid} ({p})"
            per[key] = float(next(iter(r["per_problem_losses"].values())))
        col.per_problem = per
        if col.failed:
            col.loss = math.inf
        elif col.missing:
            col.loss = None
        else:
            col.loss = cfg.loss.aggregate(per)
