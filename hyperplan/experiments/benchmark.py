"""``hyperplan benchmark``: fixed planner configurations on a problem set, as OMPL users benchmark.

Each configuration plans each problem ``runs`` times, once per run with the
time limit t (no re-planning: one run = one planning query). Every run is
one job of the local pool or the Dask cluster, stored as it finishes in
``<output>/hyperplan.sqlite`` (job id ``<label>/<problem id>/<run>``), so a
killed benchmark resumes where it stopped with the same command. A problem
that does not load, or whose start or goal is invalid, is recorded in
``invalid.yaml`` and the tables, and the others go on.

Statistics, per configuration and per problem, and per configuration and
class (a problem's class is the name of its folder, as ``problems generate``
and ``problems import-mbm`` lay them out):

* ``solved %``: runs with an exact solution;
* ``median time``: median planning time of the solved runs, seconds;
* ``q time``: the q-quantile of planning time over all runs, an unsolved run
  counting as t (so it reads ``> t`` when fewer than a fraction q solved);
* ``length``: median path length of the solved runs.

Outputs in ``<output>`` (written by :mod:`.benchmark_report`): ``benchmark.md`` (per class, then per problem),
``benchmark.csv`` (one row per configuration and problem), ``classes.csv``
and ``benchmark.png`` (box plots of planning time per class, unsolved at t).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..constants import SEGMENT_FRACTION
from ..engines.describe import engine_registry
from ..errors import UserError
from ..executors.dask_address import probe_scheduler
from ..optimizers.space import SearchSpace
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION
from ..planning.records import shown
from ..planning.validation import VAMP_FACTOR
from ..problems.problem import load_problem
from ..problems.sets import problem_header
from ..robot.model import RobotModel
from ..storage.store import open_store, open_study
from ..study.best_config import read_planner_config
from ..study.config import RunConfig
from ..study.losses import get_loss
from ..study.progress import LiveProgress
from ..study.runner import Ask, Scored, executor_for, planning_job, run_jobs

FINGERPRINT_KEYS = ["configs", "problems", "time", "runs", "engine", "representation", "collision"]


@dataclass(frozen=True)
class BenchConfig:
    label: str
    planner: str
    params: dict[str, Any]
    file: str | None = None    # the configuration file it came from (None: --planner/--param)

    def config(self) -> dict[str, Any]:
        return {"planner": self.planner, **self.params}


@dataclass
class ProblemEntry:
    path: str
    id: str
    cls: str
    invalid: str | None = None


def problem_files(items: list[str], every: int = 1) -> list[Path]:
    """Problem files from files and folders (a folder: its problem files, sorted), every ``every``-th of each."""
    out: list[Path] = []
    for item in items:
        p = Path(item)
        if p.is_dir():
            found = sorted(f for f in p.rglob("*.yaml") if problem_header(f) is not None)
            if not found:
                raise UserError("no problem files in this folder", file=str(p))
            out += found[::every]
        elif p.is_file():
            out.append(p)
        else:
            raise UserError("no such problem file or folder", file=str(p))
    if every > 1 and all(Path(i).is_file() for i in items):
        out = out[::every]
    return out


def check_problem(path: Path) -> ProblemEntry:
    """Load a problem and check its start and goal; a user error makes it invalid, not fatal."""
    try:
        problem = load_problem(path)
        checker = RobotModel(problem.robot, problem.other_joints).checker(problem.scene.obstacles)
        for name, q in (("start", problem.start), ("goal", problem.goal)):
            if not problem.robot.in_bounds(q):
                return ProblemEntry(str(path), problem.id, path.parent.name, f"the {name} state is out of bounds")
            contact = checker.contact(q)
            if contact:
                return ProblemEntry(str(path), problem.id, path.parent.name,
                                    f"the {name} state is in collision ({contact})")
        return ProblemEntry(str(path), problem.id, path.parent.name)
    except UserError as err:
        header = problem_header(path) or {}
        pid = header.get("id") if isinstance(header.get("id"), str) else path.stem
        return ProblemEntry(str(path), pid, path.parent.name, str(err))


def read_configs(config_files: list[str], planner: str | None, params: dict[str, str]) -> list[BenchConfig]:
    """The configurations to compare: each --config file, then --planner/--param; default RRTConnect."""
    out: list[BenchConfig] = []
    for f in config_files:
        name, p = read_planner_config(f)
        out.append(BenchConfig(Path(f).stem, name, dict(p), str(f)))
    if planner or params or not out:
        out.append(BenchConfig(planner or "RRTConnect", planner or "RRTConnect", dict(params)))
    labels = [c.label for c in out]
    for i, c in enumerate(out):
        if labels.count(c.label) > 1:
            out[i] = BenchConfig(f"{c.label}-{labels[:i].count(c.label) + 1}", c.planner, c.params, c.file)
    return out


def validate_configs(configs: list[BenchConfig], engine: str) -> list[BenchConfig]:
    """Parameters parsed by the engine's registry (unknown planner or parameter: one-line error)."""
    registry = engine_registry(engine)
    out = []
    for c in configs:
        try:
            out.append(BenchConfig(c.label, c.planner, registry.get(c.planner).parse_params(c.params), c.file))
        except UserError as err:
            if c.file is None:
                raise
            raise UserError(err.detail, file=c.file, field="planner" if c.planner not in registry else "params") \
                from None
    return out


def bench_run_config(configs: list[BenchConfig], problems: list[str], *, time: float, output: Path, engine: str,
                     workers: int, representation: str = "mesh", collision: str = "mesh",
                     scheduler: str | None = None):
    """The benchmark as a run config, for the job loop: one budget t, one planning query per job.

    Its loss (stored with each job, L_q of the one run) is not what the tables
    report: they are computed from the run records."""
    planners = sorted({c.planner for c in configs})
    space = SearchSpace.from_dict({"parameters": {"planner": {"type": "categorical", "choices": planners,
                                                              "default": planners[0]}}})
    return RunConfig(file=str(output / "benchmark"), problems=list(problems), loss=get_loss("L_q"),
                     min_budget=time, max_budget=time, eta=3, optimizer="random", seed=0, brackets=None,
                     n_configs=None, bohb={}, space=space, engine=engine, workers=workers, output=output,
                     representation=representation, memory_limit_mb=None,
                     octomap_resolution=DEFAULT_OCTOMAP_RESOLUTION, max_runs=1, simplify_time=1.0,
                     segment_fraction=SEGMENT_FRACTION, collision=collision, executor="dask" if scheduler else "local",
                     scheduler=scheduler,
                     # VAMP's spheres are not conservative: every solution is re-checked on the meshes
                     validate_paths=VAMP_FACTOR if collision == "vamp" else None)


def run_benchmark(configs: list[BenchConfig], problems: list[ProblemEntry], *, time: float, runs: int,
                  output: Path, engine: str = "auto", workers: int = 2, executor=None,
                  scheduler: str | None = None, representation: str = "mesh", collision: str = "mesh",
                  force_new: bool = False,
                  stream=None, live: bool | None = None) -> dict[str, int]:
    """Plan every (configuration, valid problem, run) not yet stored; returns counts.

    Runs on ``executor``, else the Dask cluster at ``scheduler``, else ``workers``
    local processes. Progress goes to ``stream`` (default stdout): one line
    per run, and a live bar when it is a terminal (``live`` forces it on or off)."""
    if executor is None and scheduler:
        probe_scheduler(scheduler)  # before the output folder is made
    output.mkdir(parents=True, exist_ok=True)
    valid = [p for p in problems if p.invalid is None]
    (output / "invalid.yaml").write_text(yaml.safe_dump(
        [{"problem": p.path, "id": p.id, "reason": p.invalid} for p in problems if p.invalid], sort_keys=False))
    fingerprint = {"kind": "benchmark", "configs": {c.label: c.config() for c in configs},
                   "problems": [p.path for p in valid], "time": time, "runs": runs, "engine": engine,
                   "representation": representation,
                   # only when not the default, so stores made before this option resume
                   **({"collision": collision} if collision != "mesh" else {})}
    store = open_study(output, fingerprint, FINGERPRINT_KEYS, force_new=force_new)
    cfg = bench_run_config(configs, [p.path for p in valid], time=time, output=output, engine=engine,
                           workers=workers, representation=representation, collision=collision,
                           scheduler=scheduler)
    done = {r["job_id"] for r in store.results(include_records=False)}
    todo = [(c, p, i) for p in valid for c in configs for i in range(runs)
            if f"{c.label}/{p.id}/{i}" not in done]
    total = len(done) + len(todo)
    progress = LiveProgress("benchmark", total=total * time, done=len(done) * time, jobs=total,
                            jobs_done=len(done), stream=stream, live=live)
    finished = [len(done)]

    def next_ask() -> Ask | None:
        if not todo:
            return None
        c, p, i = todo.pop(0)
        job_id = f"{c.label}/{p.id}/{i}"
        progress.submitted()
        return Ask(job_id, c.config(), time, planning_job(cfg, c.config(), time, job_id, problems=[p.path],
                                                          max_runs=1), [p.id])

    def on_result(done_job: Scored) -> None:
        finished[0] += 1
        progress.finished(time, result_line(done_job.ask.job_id, done_job.outcome, finished[0], total))

    try:
        with progress, executor_for(cfg, executor) as ex:
            run_jobs(cfg, ex, next_ask, on_result, store=store)
    finally:
        store.close()
    return {"runs": total, "new": total - len(done), "invalid": len(problems) - len(valid)}


# ----------------------------------------------------------------------------- statistics
@dataclass
class Cell:
    """The runs of one configuration on one problem (or one class)."""

    runs: int = 0
    solved_times: list[float] = field(default_factory=list)
    all_times: list[float] = field(default_factory=list)   # unsolved runs at the time limit
    lengths: list[float] = field(default_factory=list)
    failures: int = 0   # jobs that crashed, timed out or ran out of memory
    invalid_paths: int = 0  # solutions re-validation rejected (collision: vamp), counted as unsolved

    def add(self, records: list[dict], status: str, budget: float) -> None:
        self.runs += 1
        rec = records[0] if records else None
        if status == "SUCCESS" and rec is not None and rec["status"] == "exact":
            self.solved_times.append(float(rec["time"]))
            self.all_times.append(float(rec["time"]))
            if rec.get("length") is not None:
                self.lengths.append(float(rec["length"]))
        else:
            self.all_times.append(budget)
            if status != "SUCCESS":
                self.failures += 1
            elif rec is not None and rec["status"] == "invalid_path":
                self.invalid_paths += 1

    def stats(self, q: float, budget: float) -> dict[str, Any]:
        solved = len(self.solved_times)
        qt = float(np.quantile(self.all_times, q)) if self.all_times else None
        return {"runs": self.runs, "solved": solved,
                "solved_pct": 100.0 * solved / self.runs if self.runs else None,
                "median_time": float(np.median(self.solved_times)) if solved else None,
                "q_time": qt, "q_censored": qt is not None and qt >= budget,
                "length": float(np.median(self.lengths)) if self.lengths else None,
                "failures": self.failures, "invalid_paths": self.invalid_paths}


def summarize(output: Path, problems: list[ProblemEntry], configs: list[BenchConfig], *, time: float,
              q: float) -> dict[str, Any]:
    """Per (configuration, problem) and (configuration, class) statistics from the store."""
    by_id = {p.id: p for p in problems}
    per_problem: dict[tuple[str, str], Cell] = defaultdict(Cell)
    per_class: dict[tuple[str, str], Cell] = defaultdict(Cell)
    labels = {c.label for c in configs}
    with open_store(output) as store:
        rows = store.results()
    for r in rows:
        label, pid, _ = r["job_id"].rsplit("/", 2)
        if label not in labels or pid not in by_id:
            continue
        for cell in (per_problem[(label, pid)], per_class[(label, by_id[pid].cls)],
                     per_class[(label, "all")]):
            cell.add(r["records"] or [], r["status"], time)
    return {"problems": {k: v.stats(q, time) for k, v in per_problem.items()},
            "classes": {k: v.stats(q, time) for k, v in per_class.items()},
            "times": {k: list(v.all_times) for k, v in per_class.items()}}


def result_line(job_id: str, outcome, done: int, total: int) -> str:
    """One line per finished run, for logs."""
    rec = outcome.records[0] if outcome.records else None
    what = (f"{shown(rec.status)} in {rec.time:.3f} s" if rec is not None and outcome.status.value == "SUCCESS"
            else outcome.status.value + (f": {outcome.message}" if outcome.message else ""))
    return f"[{done:5d}/{total}] {job_id}: {what}"
