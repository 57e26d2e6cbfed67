"""``hyperplan evaluate``: the paper's Table I row for an optimized configuration.

For one run (its problems, loss and engine) the optimized configuration and
the baseline (default :func:`~hyperplan.baseline.default_baseline`: OMPL's
default RRTConnect for L_q and D_q, default RRT* for C_q) are evaluated at the
test budget ``t`` (the time per problem of every test job; default: the run
config's ``test_budget``, else its largest budget; the 2021 code tested at 120 s for speed, 300 s for
convergence) on these sets, one column each::

    optimized          optimized config, the training problems
    baseline           baseline, the training problems
    octomap            optimized config, the training problems as octomaps
    baseline, octomap  baseline, the same octomaps
    within class       optimized config, the other problem files in the training problems' folders
    across classes     optimized config, every problem of the same robot under the
                       generated root (default scenes/generated), training problems excluded

(the last two only when asked: ``--within-class``, ``--across-classes``).
"Same robot" means the same physical robot (:mod:`hyperplan.robot.identity`:
Baxter's two arm files are one robot); a problem file is a YAML mapping with ``robot``, ``start``/``goal`` (or a
``request``) and a ``scene``.

Every column's value is the run's loss over its set: the mean of per-problem
losses. Each (configuration, representation, problem) is one job of one
problem at the test budget, so columns that share problems share jobs, jobs
run in parallel on the run's executor, and each result is committed to the
evaluation store (``<run>/evaluate/hyperplan.sqlite``, the same SQLite store
as optimize's) as it arrives. A killed evaluate re-runs only the jobs
without a result. Job ids name the configuration (by a hash of it), the
representation (and octomap resolution), the budget and the problem file, so
a later evaluate with another budget or configuration adds jobs to the same
store and reuses what matches.

A column whose loss is over the N/A threshold (default 600), or with a
failed job (worker crash or timeout), prints as ``N/A`` (the paper: such
losses mean a test case timed out and are not meaningful).

``run.yaml`` in a run directory (written by ``optimize``) is the run config
with every path made absolute; runs from before it existed need
``--run-config`` (the config file they were made with).
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import dataclasses
import functools
import hashlib
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import yaml

from .baseline import default_baseline
from .config import CONFIGS_DIR, RunConfig, load_config
from .config_file import read_planner_config, split_config
from .errors import UserError
from .engines.describe import resolve_engine  # noqa: F401 - re-exported for portfolio

RUN_CONFIG = "run.yaml"
EVAL_DIR = "evaluate"
NA_THRESHOLD = 600.0
DEFAULT_GENERATED_ROOT = CONFIGS_DIR.parent / "scenes" / "generated"

#: Table I's columns: (title, which configuration, representation, problem set)
COLUMNS = [
    ("optimized", "optimized", "mesh", "training"),
    ("baseline", "baseline", "mesh", "training"),
    ("octomap", "optimized", "octomap", "training"),
    ("baseline, octomap", "baseline", "octomap", "training"),
    ("within class", "optimized", "mesh", "within"),
    ("across classes", "optimized", "mesh", "across"),
]
#: the parts of the run config an evaluation store is tied to
EVAL_FINGERPRINT = ["loss", "engine", "max_runs", "simplify_time", "segment_fraction"]


# ----------------------------------------------------------------------------- run configs
def run_config_dict(cfg: RunConfig) -> dict[str, Any]:
    """The run config as a self-contained config file: absolute paths, the space inline."""
    loss = dict(cfg.loss.params())
    out: dict[str, Any] = {
        "problems": [str(Path(p).resolve()) for p in cfg.problems],
        "loss": loss,
        "budgets": {"min": cfg.min_budget, "max": cfg.max_budget, "eta": cfg.eta},
        "optimizer": {"name": cfg.optimizer, "seed": cfg.seed, **cfg.bohb},
        "space": cfg.space.to_dict(),
        "engine": cfg.engine,
        "workers": cfg.workers,
        "output": str(Path(cfg.output).resolve()),
        "representation": cfg.representation,
        "octomap_resolution": cfg.octomap_resolution,
        "max_runs": cfg.max_runs,
        "simplify_time": cfg.simplify_time,
        "segment_fraction": cfg.segment_fraction,
    }
    if cfg.brackets is not None:
        out["optimizer"]["brackets"] = cfg.brackets
    if cfg.n_configs is not None:
        out["optimizer"]["n_configs"] = cfg.n_configs
    if cfg.memory_limit_mb is not None:
        out["memory_limit_mb"] = cfg.memory_limit_mb
    if cfg.robot:
        out["robot"] = str(cfg.robot)
    if cfg.test_budget is not None:
        out["test_budget"] = cfg.test_budget
    out["executor"] = {"kind": cfg.executor, **({"scheduler": cfg.scheduler} if cfg.scheduler else {})}
    return out


def write_run_config(cfg: RunConfig) -> Path:
    """Write ``run.yaml`` into the run's output directory (what evaluate/report/portfolio read)."""
    out = Path(cfg.output)
    out.mkdir(parents=True, exist_ok=True)
    path = out / RUN_CONFIG
    text = (f"# The run config of {cfg.file}, paths made absolute (written by hyperplan optimize).\n"
            + yaml.safe_dump(run_config_dict(cfg), sort_keys=False))
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)
    return path


def load_run(run_dir: str | Path | None, run_config: str | Path | None = None) -> RunConfig:
    """The RunConfig of a run directory (its ``run.yaml``, or ``run_config`` when given)."""
    if run_config is not None:
        cfg = load_config(run_config)
        if run_dir is not None:
            cfg.output = Path(run_dir)
        return cfg
    if run_dir is None:
        raise UserError("give a run directory or --run-config")
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UserError("no such run directory", file=str(run_dir))
    path = run_dir / RUN_CONFIG
    if not path.is_file():
        raise UserError(f"no {RUN_CONFIG} (runs from before it was written): pass --run-config "
                        "CONFIG.yaml, the config the run was made with", file=str(run_dir))
    cfg = load_config(path)
    cfg.output = run_dir
    return cfg


def best_of_run(run_dir: str | Path) -> dict[str, Any]:
    """The run's best configuration (``best.yaml``, else the store's best) as a flat config."""
    run_dir = Path(run_dir)
    best = run_dir / "best.yaml"
    if best.is_file():
        planner, params = read_planner_config(best)
        return {"planner": planner, **params}
    from .store import open_store
    with open_store(run_dir) as store:
        row = store.best()
    if row is None:
        raise UserError("the run has no successful evaluation yet (no best configuration)", file=str(run_dir))
    return dict(row["config"])


def describe_config(config: dict[str, Any]) -> str:
    """``RRTConnect, range=96.1, intermediate_states=False``: the paper's second column."""
    planner, params = split_config(dict(config))
    parts = [planner]
    for k, v in params.items():
        if isinstance(v, float):
            v = f"{v:.3g}"
        parts.append(f"{k}={v}")
    return ", ".join(parts)


def config_hash(config: dict[str, Any]) -> str:
    text = json.dumps(config, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:10]


# ----------------------------------------------------------------------------- problem sets
def _problem_header(path: Path) -> dict | None:
    """The YAML mapping of a problem file, or None when the file is something else."""
    try:
        data = yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return None
    if not isinstance(data, dict) or "robot" not in data:
        return None
    if "request" in data or ("scene" in data and "start" in data and "goal" in data):
        return data
    return None


def problem_robot(path: str | Path) -> str | None:
    """The resolved robot file of a problem file, or None when it is no problem file."""
    path = Path(path)
    data = _problem_header(path)
    if data is None or not isinstance(data.get("robot"), str):
        return None
    robot = Path(data["robot"])
    return str((robot if robot.is_absolute() else path.parent / robot).resolve())


def problem_robot_identity(path: str | Path) -> str | None:
    """The physical robot a problem file plans for, or None when it is no problem file."""
    path = Path(path).resolve()
    try:
        mtime = path.stat().st_mtime_ns
    except OSError:
        return None
    return _problem_robot_identity(str(path), mtime)


@functools.lru_cache(maxsize=8192)
def _problem_robot_identity(path: str, mtime: int) -> str | None:
    # cached: a grid scans the same few hundred files for every row
    from .robot.identity import robot_identity
    robot = problem_robot(path)
    return None if robot is None else robot_identity(robot)


def _robots(cfg: RunConfig) -> set[str]:
    robots = {problem_robot_identity(p) for p in cfg.problems}
    robots.discard(None)
    return robots


def within_class_problems(cfg: RunConfig) -> list[str]:
    """The other problem files (same robot) in the folders of the training problems."""
    training = {str(Path(p).resolve()) for p in cfg.problems}
    robots = _robots(cfg)
    out: list[str] = []
    for folder in dict.fromkeys(Path(p).resolve().parent for p in cfg.problems):
        for f in sorted(folder.glob("*.yaml")):
            s = str(f.resolve())
            if s not in training and s not in out and problem_robot_identity(f) in robots:
                out.append(s)
    return out


def across_class_problems(cfg: RunConfig, root: str | Path | None = None) -> list[str]:
    """Every problem file of the same robot under ``root`` (recursively), training problems excluded."""
    root = Path(root) if root is not None else DEFAULT_GENERATED_ROOT
    if not root.is_dir():
        raise UserError("--across-classes: no such folder of problems (set it with --generated-root)",
                        file=str(root))
    training = {str(Path(p).resolve()) for p in cfg.problems}
    robots = _robots(cfg)
    out = []
    for f in sorted(root.rglob("*.yaml")):
        s = str(f.resolve())
        if s not in training and problem_robot_identity(f) in robots:
            out.append(s)
    return out


def first_per_class(paths: list[str], n: int) -> list[str]:
    """The first ``n`` problems (in file order) of each class folder: a sample of a generated set,
    whose instances are independent draws, so the first ``n`` are as random as any ``n``."""
    kept: dict[Path, int] = {}
    out = []
    for p in paths:
        folder = Path(p).parent
        if kept.get(folder, 0) < n:
            kept[folder] = kept.get(folder, 0) + 1
            out.append(p)
    return out


# ----------------------------------------------------------------------------- the evaluation
@dataclass
class EvalJob:
    job_id: str
    config_name: str
    config: dict[str, Any]
    representation: str
    problem: str


@dataclass
class Column:
    title: str
    config_name: str
    representation: str
    problem_set: str
    problems: list[str]
    loss: float | None = None        # None: no problems; inf: a job failed
    per_problem: dict[str, float] = field(default_factory=dict)
    failed: list[str] = field(default_factory=list)
    invalid: list[str] = field(default_factory=list)   # problems whose start/goal is in collision
    missing: int = 0


@dataclass
class Evaluation:
    label: str
    config: dict[str, Any]
    budget: float
    loss_name: str
    columns: list[Column]
    na_threshold: float
    store_dir: Path
    engine: str = ""
    wall_time: float = 0.0
    jobs_run: int = 0
    jobs_reused: int = 0
    baseline: dict[str, Any] = field(default_factory=dict)

    def values(self) -> dict[str, float | None]:
        return {c.title: c.loss for c in self.columns}


def _job_id(name: str, config: dict, representation: str, resolution: float, budget: float,
            problem: str) -> str:
    rep = representation if representation == "mesh" else f"octomap@{resolution:g}"
    return f"{name}:{config_hash(config)}|{rep}|t={budget:g}|{problem}"


def plan_jobs(cfg: RunConfig, configs: dict[str, dict], columns: list[Column], budget: float) -> list[EvalJob]:
    jobs: dict[str, EvalJob] = {}
    for col in columns:
        config = configs[col.config_name]
        for p in col.problems:
            jid = _job_id(col.config_name, config, col.representation, cfg.octomap_resolution, budget, p)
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
             executor=None, say: Callable[[str], None] = print,
             max_jobs: int | None = None) -> Evaluation:
    """Evaluate ``config`` and the baseline on the Table I sets; resumable (see the module doc)."""
    from .optimize import planning_job, problem_ids, score
    from .store import open_study

    if budget is None:
        budget = cfg.test_budget if cfg.test_budget is not None else cfg.max_budget
    budget = float(budget)
    if not (budget > 0) or not math.isfinite(budget):
        raise UserError(f"--budget: expected a positive number of seconds, got {budget!r}")
    if not (na_threshold > 0):
        raise UserError(f"--na-threshold: expected a positive loss, got {na_threshold!r}")
    problem_ids(cfg)   # the training problems load and share the robot
    cfg.engine = resolve_engine(cfg.engine)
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

    store_dir = Path(store_dir) if store_dir is not None else Path(cfg.output) / EVAL_DIR
    fp = {k: v for k, v in cfg.fingerprint_dict().items() if k in EVAL_FINGERPRINT}
    fp["kind"] = "evaluate"
    store = open_study(store_dir, fp, None, config_file=str(store_dir), force_new=force_new)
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
        ran = _run_jobs(cfg, store, todo, budget, executor, say, planning_job, score)
        evaluation = Evaluation(label or _default_label(cfg), dict(config), budget, cfg.loss.name,
                                columns, float(na_threshold), store_dir, cfg.engine, jobs_run=ran,
                                jobs_reused=reused, baseline=dict(configs["baseline"]))
        _fill_columns(cfg, store, evaluation, configs)
    finally:
        store.close()
    evaluation.wall_time = time.monotonic() - started
    return evaluation


def _run_jobs(cfg, store, todo: list[EvalJob], budget: float, executor, say, planning_job, score) -> int:
    if not todo:
        return 0
    from .problem import load_problem
    own = executor is None
    if own:
        from .executors import make_executor
        executor = make_executor(cfg, workers=min(cfg.workers, len(todo)))
    slots = getattr(executor, "slots", cfg.workers)
    pending = list(todo)
    running: dict[cf.Future, EvalJob] = {}
    n = 0
    t0 = time.monotonic()
    try:
        while pending or running:
            while pending and len(running) < slots:
                job = pending.pop(0)
                store.log_ask(job.job_id, job.config, budget)
                pj = planning_job(cfg, job.config, budget, job.job_id, problems=[job.problem])
                pj = dataclasses.replace(pj, representation=job.representation)
                running[executor.submit(pj)] = job
            finished, _ = cf.wait(list(running), return_when=cf.FIRST_COMPLETED)
            for future in finished:
                job = running.pop(future)
                outcome = future.result()
                pid = load_problem(job.problem).id
                status, loss, per_problem = score(cfg, outcome, budget, [pid])
                store.log_result(job.job_id, status.value, loss, per_problem,
                                 [r.to_dict() for r in outcome.records], outcome.wall_time, outcome.worker,
                                 {**outcome.timings, "message": outcome.message} if outcome.message
                                 else outcome.timings)
                n += 1
                value = f"{loss:.4g}" if loss is not None else status.value
                say(f"[{n:4d}/{len(todo)}] {time.monotonic() - t0:6.0f}s  {job.config_name:9s} "
                    f"{job.representation:7s} {pid}: {value}")
    finally:
        if own:
            executor.close()
    return n


def _fill_columns(cfg, store, evaluation: Evaluation, configs) -> None:
    results = {r["job_id"]: r for r in store.results(include_records=True)}
    from .problem import load_problem
    for col in evaluation.columns:
        if not col.problems:
            col.loss = None
            continue
        config = configs[col.config_name]
        per: dict[str, float] = {}
        for p in col.problems:
            jid = _job_id(col.config_name, config, col.representation, cfg.octomap_resolution,
                          evaluation.budget, p)
            r = results.get(jid)
            pid = load_problem(p).id
            if r is None:
                col.missing += 1
                continue
            if r["status"] != "SUCCESS":
                col.failed.append(pid)
                continue
            if any(rec.get("status") in ("invalid_start", "invalid_goal") for rec in r["records"] or []):
                col.invalid.append(pid)
            key = pid if pid not in per else f"{pid} ({p})"
            per[key] = float(next(iter(r["per_problem_losses"].values())))
        col.per_problem = per
        if col.failed:
            col.loss = math.inf
        elif col.missing:
            col.loss = None
        else:
            col.loss = cfg.loss.aggregate(per)


# ----------------------------------------------------------------------------- tables
def format_loss(value: float | None, na_threshold: float = NA_THRESHOLD) -> str:
    if value is None:
        return "–"
    if not math.isfinite(value) or value > na_threshold:
        return "N/A"
    return f"{value:.2f}" if value >= 0.01 else f"{value:.3g}"


TABLE_HEADER = ["problem class", "optimized planner configuration"] + [c[0] for c in COLUMNS]


def table_rows(evaluations: list[Evaluation]) -> list[list[str]]:
    rows = []
    for ev in evaluations:
        vals = ev.values()
        rows.append([ev.label, describe_config(ev.config)]
                    + [format_loss(vals.get(t), ev.na_threshold) if t in vals else "–" for t, *_ in COLUMNS])
    return rows


def markdown_table(evaluations: list[Evaluation]) -> str:
    rows = table_rows(evaluations)
    lines = ["| " + " | ".join(TABLE_HEADER) + " |",
             "| " + " | ".join(["---", "---"] + ["---:"] * len(COLUMNS)) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def notes(ev: Evaluation) -> list[str]:
    out = [f"{ev.loss_name} at t = {ev.budget:g} s per problem, {ev.engine} engine; losses over {ev.na_threshold:g} "
           "(or with a failed job) print as N/A; – = not evaluated; baseline: "
           f"{describe_config(ev.baseline) if ev.baseline else '?'}"
           f"{'' if len(ev.baseline) > 1 else ' (default parameters)'}."]
    for c in ev.columns:
        bits = [f"{len(c.problems)} problem(s)"]
        if c.invalid:
            bits.append(f"start or goal in collision in {len(c.invalid)} ({', '.join(c.invalid[:5])}"
                        f"{', ...' if len(c.invalid) > 5 else ''})")
        if c.failed:
            bits.append(f"failed jobs: {', '.join(c.failed[:5])}")
        if c.missing:
            bits.append(f"{c.missing} not evaluated yet")
        out.append(f"{c.title}: " + "; ".join(bits))
    return out


def write_tables(evaluations: list[Evaluation], out_dir: str | Path, stem: str = "table1") -> dict[str, Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    md = out_dir / f"{stem}.md"
    text = markdown_table(evaluations) + "\n" + "".join(f"- {n}\n" for ev in evaluations for n in notes(ev))
    md.write_text(text)
    csv_path = out_dir / f"{stem}.csv"
    with open(csv_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(TABLE_HEADER)
        w.writerows(table_rows(evaluations))
    raw = out_dir / f"{stem}.json"
    raw.write_text(json.dumps([{
        "label": ev.label, "config": ev.config, "baseline": ev.baseline, "budget": ev.budget, "loss": ev.loss_name, "engine": ev.engine,
        "na_threshold": ev.na_threshold,
        "columns": {c.title: {"loss": c.loss if c.loss is None or math.isfinite(c.loss) else "inf",
                              "configuration": c.config_name, "representation": c.representation,
                              "problems": c.problems, "per_problem": c.per_problem, "failed": c.failed,
                              "invalid_start_or_goal": c.invalid, "missing": c.missing}
                    for c in ev.columns}} for ev in evaluations], indent=1, default=str))
    return {"markdown": md, "csv": csv_path, "json": raw}


def print_summary(ev: Evaluation, stream=None) -> None:
    stream = stream or sys.stdout
    print(markdown_table([ev]), file=stream)
    for n in notes(ev):
        print(f"  {n}", file=stream)
