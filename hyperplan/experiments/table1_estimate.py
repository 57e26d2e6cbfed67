"""How long a Table I grid takes: planning budget and job counts per row, and the wall time they imply.

Every job plans for its whole budget (speed losses replan until the budget
is spent; convergence makes m runs of t/m), so a row costs

    optimize:  sum over the schedule's jobs of budget x (training problems)
    evaluate:  test budget x (evaluation jobs: 4 x training problems with
               octomaps, 2 x without, + within class + across classes)

planner-seconds, plus a per-job overhead (worker hand-off, octomap building,
the optimizer's model, the store's commits) and a per-row overhead (loading
the engine, starting workers for optimize and for evaluate, scanning the
problem sets). Wall time ≈ (planner-seconds + jobs x job overhead) / workers
+ row overhead. Both overheads are measured from the rows already finished
under the grid's output folder when there are any (the job overhead from the
stores' wall times per job, the row overhead from what remains of the row's
wall time).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from ..optimizers.hyperband import hyperband_schedule
from ..problems.sets import across_class_problems, first_per_class, within_class_problems
from ..storage.store import open_store
from ..study.config import load_config
from .table1 import ROW_FILE, GridSettings, Row, scaled_overrides

DEFAULT_OVERHEAD = (0.5, 60.0)   # seconds per job, per row: a guess, used when nothing was measured


@dataclass
class RowCost:
    key: str
    optimize_jobs: int
    optimize_seconds: float      # planner-seconds
    evaluate_jobs: int
    evaluate_seconds: float

    @property
    def jobs(self) -> int:
        return self.optimize_jobs + self.evaluate_jobs

    @property
    def seconds(self) -> float:
        return self.optimize_seconds + self.evaluate_seconds

    def wall(self, job_overhead: float, row_overhead: float, workers: int) -> float:
        return (self.seconds + self.jobs * job_overhead) / workers + row_overhead


def row_cost(row: Row, s: GridSettings) -> RowCost:
    cfg = load_config(row.config, scaled_overrides(row.config, s, s.out / row.key / "optimize", row.key))
    n = len(cfg.problems)
    if cfg.optimizer == "random":
        schedule_jobs, per_problem = cfg.n_configs or 0, (cfg.n_configs or 0) * cfg.max_budget
    else:
        schedule = hyperband_schedule(cfg.min_budget, cfg.max_budget, cfg.eta, cfg.brackets)
        schedule_jobs, per_problem = sum(sum(b.n) for b in schedule), sum(b.cost for b in schedule)
    across = across_class_problems(cfg)
    if s.across_per_class is not None:
        across = first_per_class(across, s.across_per_class)
    evaluate_jobs = n * (4 if s.octomap else 2) + len(within_class_problems(cfg)) + len(across)
    test = cfg.test_budget if cfg.test_budget is not None else cfg.max_budget
    return RowCost(row.key, schedule_jobs, per_problem * n, evaluate_jobs, evaluate_jobs * test)


def measured_overhead(rows: list[Row], s: GridSettings) -> tuple[float, float, int] | None:
    """(overhead per job, overhead per row, rows measured) from finished rows, or None."""
    job_extra, jobs, row_extra, measured = 0.0, 0, 0.0, 0
    for row in rows:
        path = s.out / row.key / ROW_FILE
        if not path.is_file():
            continue
        data = json.loads(path.read_text())
        if data.get("settings") != s.key():
            continue
        n_train = len(data.get("training_problems") or []) or 3
        walls = 0.0
        for store_dir, per_job_problems in ((s.out / row.key / "optimize", n_train),
                                            (s.out / row.key / "evaluate", 1)):
            with open_store(store_dir) as store:
                for r in store.results(include_records=False):
                    if r["wall_time"] is None:
                        continue
                    walls += r["wall_time"]
                    job_extra += max(r["wall_time"] - r["budget"] * per_job_problems, 0.0)
                    jobs += 1
        row_extra += max(data["wall_seconds"] - walls / _workers(row, s), 0.0)
        measured += 1
    if not measured or jobs == 0:
        return None
    return job_extra / jobs, row_extra / measured, measured


def _workers(row: Row, s: GridSettings) -> int:
    return load_config(row.config, scaled_overrides(row.config, s, Path(os.devnull))).workers


def print_estimate(rows: list[Row], s: GridSettings, job_overhead: float | None = None,
                   row_overhead: float | None = None) -> None:
    measured = measured_overhead(rows, s)
    source = (f"measured on {measured[2]} finished row(s) under {s.out}" if measured
              else "a guess: no finished rows")
    if job_overhead is not None and row_overhead is not None:
        source = "given"
    job_overhead = job_overhead if job_overhead is not None else (measured or DEFAULT_OVERHEAD)[0]
    row_overhead = row_overhead if row_overhead is not None else (measured or DEFAULT_OVERHEAD)[1]
    print(f"scale {s.scale:g}{'' if s.iterations is None else f', {s.iterations} iterations'}"
          f"{'' if s.across_per_class is None else f', {s.across_per_class} across per class'}; "
          f"overhead {job_overhead:.2f} s per job, {row_overhead:.0f} s per row ({source})")
    print(f"{'row':22s} {'opt jobs':>8s} {'opt plan-s':>11s} {'eval jobs':>9s} {'eval plan-s':>11s} {'wall h':>7s}")
    total = 0.0
    for row in rows:
        c = row_cost(row, s)
        wall = c.wall(job_overhead, row_overhead, _workers(row, s))
        total += wall
        print(f"{row.key:22s} {c.optimize_jobs:8d} {c.optimize_seconds:11.0f} {c.evaluate_jobs:9d} "
              f"{c.evaluate_seconds:11.0f} {wall / 3600:7.2f}")
    print(f"total: {total / 3600:.2f} h wall ({total:.0f} s)")
