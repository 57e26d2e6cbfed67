"""Table I: its columns, the evaluations that fill them (:mod:`hyperplan.experiments.evaluate`), and their text."""

from __future__ import annotations

import csv
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import constants
from ..study.best_config import describe_config

#: losses above this print as N/A (the paper: such a test case timed out)
NA_THRESHOLD = constants.NA_THRESHOLD

#: Table I's columns: (title, which configuration, representation, problem set)
COLUMNS = [
    ("optimized", "optimized", "mesh", "training"),
    ("baseline", "baseline", "mesh", "training"),
    ("octomap", "optimized", "octomap", "training"),
    ("baseline, octomap", "baseline", "octomap", "training"),
    ("within class", "optimized", "mesh", "within"),
    ("across classes", "optimized", "mesh", "across"),
]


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
    solutions: int = 0       # exact runs, re-validated ones included (with validate_paths)
    invalid_paths: int = 0   # of those, the ones re-validation rejected (status invalid_path)
    problems_solved: int = 0     # with at least one exact run
    runs: int = 0
    runs_solved: int = 0

    def cell(self, na_threshold: float) -> str:
        """The table's text: the loss, or N/A with the count when some problems cannot be planned here
        (start or goal in collision in this representation): their penalty losses are no measurement."""
        if self.invalid and self.loss is not None:
            return f"N/A ({len(self.invalid)}/{len(self.problems)} invalid)"
        return format_loss(self.loss, na_threshold)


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
    collision: str = "mesh"  # the robot's collision model in every column
    wall_time: float = 0.0
    jobs_run: int = 0
    jobs_reused: int = 0
    baseline: dict[str, Any] = field(default_factory=dict)

    def values(self) -> dict[str, float | None]:
        return {c.title: c.loss for c in self.columns}


COLLISION_NOTES = {"spheres": ", robot as spheres",
                   "vamp": ", robot and scene as VAMP's spheres (not conservative; paths re-validated on meshes "
                           "when validate_paths is on)"}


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
        cols = {c.title: c for c in ev.columns}
        rows.append([ev.label, describe_config(ev.config)]
                    + [cols[t].cell(ev.na_threshold) if t in cols else "–" for t, *_ in COLUMNS])
    return rows


def markdown_table(evaluations: list[Evaluation]) -> str:
    rows = table_rows(evaluations)
    lines = ["| " + " | ".join(TABLE_HEADER) + " |",
             "| " + " | ".join(["---", "---"] + ["---:"] * len(COLUMNS)) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def notes(ev: Evaluation) -> list[str]:
    out = [f"{ev.loss_name} at t = {ev.budget:g} s per problem, {ev.engine} engine"
           f"{COLLISION_NOTES.get(ev.collision, '')}; losses over {ev.na_threshold:g} "
           "(or with a failed job) print as N/A, and so do columns with problems whose start or goal is in "
           "collision in that representation (with the count); – = not evaluated; baseline: "
           f"{describe_config(ev.baseline) if ev.baseline else '?'}"
           f"{'' if len(ev.baseline) > 1 else ' (default parameters)'}."]
    for c in ev.columns:
        bits = [f"{len(c.problems)} problem(s)"]
        if c.runs:
            bits.append(f"solved {c.problems_solved}/{len(c.problems)} problems, {c.runs_solved}/{c.runs} runs")
        if c.invalid:
            bits.append(f"start or goal in collision in {len(c.invalid)} ({', '.join(c.invalid[:5])}"
                        f"{', ...' if len(c.invalid) > 5 else ''}): not plannable, so the column is N/A "
                        f"(the loss over its penalties would be {format_loss(c.loss, ev.na_threshold)})")
        if c.failed:
            bits.append(f"failed jobs: {', '.join(c.failed[:5])}")
        if c.missing:
            bits.append(f"{c.missing} not evaluated yet")
        if c.invalid_paths:
            bits.append(f"{c.invalid_paths} of {c.solutions} solutions rejected by re-validation "
                        "(counted as unsolved)")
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
                              "collision": ev.collision,
                              "problems": c.problems, "per_problem": c.per_problem, "failed": c.failed,
                              "invalid_start_or_goal": c.invalid, "missing": c.missing,
                              "solutions": c.solutions, "invalid_paths": c.invalid_paths,
                              "problems_solved": c.problems_solved, "runs": c.runs, "runs_solved": c.runs_solved}
                    for c in ev.columns}} for ev in evaluations], indent=1, default=str))
    return {"markdown": md, "csv": csv_path, "json": raw}


def print_summary(ev: Evaluation, stream=None) -> None:
    stream = stream or sys.stdout
    print(markdown_table([ev]), file=stream)
    for n in notes(ev):
        print(f"  {n}", file=stream)
