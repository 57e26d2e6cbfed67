"""The paper's Table I as one resumable grid: optimize + evaluate per row, one merged table.

A grid folder (``configs/paper``) holds ``published.yaml`` (the paper's rows
in its order, each with its key, the printed configuration and the published
losses) and one run config ``<key>.yaml`` per row. For every selected row,
:func:`run_grid`:

1. loads the row's config with every budget multiplied by ``scale`` (the
   training budgets ``budgets.max``/``min`` and the test budget
   ``test_budget``; ``iterations``, and so the schedule's shape, is kept
   unless ``iterations`` is given), its output under ``<out>/<key>`` and its
   own optimizer seed (:func:`row_seed`: from the row's key, shifted by ``seed``);
2. runs (or resumes) the optimization there;
3. evaluates the best configuration and the loss's default baseline
   (:func:`~hyperplan.study.baseline.default_baseline`) at the scaled test budget
   on the training problems, their octomaps, the rest of the class and the
   other classes of the same robot (optionally only the first
   ``across_per_class`` problems of each class);
4. writes ``<out>/<key>/row.json`` (atomically) and rewrites the merged
   table ``<out>/table1.{md,csv}``.

Resume: a row with a ``row.json`` whose settings match is not redone; a row
without one resumes its optimize and evaluate stores, which keep every
finished job. So a killed grid, run again with the same command, picks up
in the row where it stopped.

The merged table has the paper's layout (groups of rows by robot and loss,
the paper's columns), our value and the paper's side by side, the ratio
baseline/optimized, and whether our row agrees with the paper's on four
questions (:func:`agreement`).
"""

from __future__ import annotations

import csv
import fnmatch
import io
import json
import math
import os
import platform
import time
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from ..engines.vamp_check import require_vamp
from ..errors import UserError
from ..fsio import atomic_write_text
from ..study.best_config import best_of_run, describe_config
from ..study.config import load_config
from ..study.optimize import run_optimization
from ..yamlio import Fields, load_yaml
from .evaluate import evaluate
from .tables import NA_THRESHOLD, format_loss, write_tables

PUBLISHED = "published.yaml"
ROW_FILE = "row.json"
#: published.yaml's column names, in Table I's order, and their titles
COLUMNS = ["optimized", "baseline", "octomap", "baseline_octomap", "within_class", "across_classes"]
TITLES = {"optimized": "optimized", "baseline": "baseline", "octomap": "octomap",
          "baseline_octomap": "baseline, octomap", "within_class": "within class",
          "across_classes": "across classes"}
CLASS_TITLES = {"box": "Box", "shelf": "Shelf", "table": "Table", "tall": "Tall pick",
                "narrow": "Narrow pick", "mixed": "Box/shelf/table"}
#: planner families, for "does the same kind of planner win"
FAMILIES = {
    "KPIECE": ("KPIECE1", "BKPIECE1", "LBKPIECE1"),
    "RRT": ("RRT", "RRTConnect", "TRRT", "BiTRRT", "LazyRRT"),
    "EST": ("EST", "BiEST", "ProjEST"),
    "PRM": ("PRM", "LazyPRM", "PRMstar", "LazyPRMstar", "SPARS", "SPARStwo"),
    "SBL": ("SBL",), "STRIDE": ("STRIDE",), "PDST": ("PDST",),
    "informed trees": ("AITstar", "BITstar", "ABITstar"),
    "RRT*": ("RRTstar", "RRTXstatic", "LBTRRT", "InformedRRTstar"),
    "SST": ("SST",),
}


def planner_family(planner: str | None) -> str | None:
    for family, members in FAMILIES.items():
        if planner in members:
            return family
    return planner


@dataclass(frozen=True)
class Row:
    """One Table I row: its config file and what the paper printed for it."""

    key: str
    robot: str
    loss: str
    problem_class: str
    config: Path
    paper_configuration: str
    paper_planner: str
    published: dict[str, float | None]
    not_reported: tuple[str, ...] = ()

    @property
    def group(self) -> str:
        return f"{self.robot.upper()}, {self.loss}"

    @property
    def title(self) -> str:
        return CLASS_TITLES.get(self.problem_class, self.problem_class)


def load_grid(folder: str | Path) -> list[Row]:
    """The rows of a grid folder, in the order of its ``published.yaml``."""
    folder = Path(folder)
    path = folder / PUBLISHED
    if not folder.is_dir():
        raise UserError("no such grid folder", file=str(folder))
    f = Fields(load_yaml(path), path)
    f.reject_unknown({"columns", "rows"})
    if f.get("columns") != COLUMNS:
        raise f.error("columns", f"expected {COLUMNS}")
    rows_data = f.require("rows")
    if not isinstance(rows_data, list) or not rows_data:
        raise f.error("rows", "expected a list of rows")
    rows = []
    for i, item in enumerate(rows_data):
        rf = Fields(item, path, f"rows[{i}]")
        rf.reject_unknown({"key", "configuration", "planner", "values", "not_reported"})
        key = rf.str("key")
        parts = key.split("-")
        if len(parts) != 3:
            raise rf.error("key", f"expected ROBOT-LOSS-CLASS, got {key!r}")
        values = rf.require("values")
        if not isinstance(values, list) or len(values) != len(COLUMNS) or not all(
                v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in values):
            raise rf.error("values", f"expected {len(COLUMNS)} numbers or null (N/A)")
        not_reported = tuple(rf.strings("not_reported", default=[]) or [])
        if set(not_reported) - set(COLUMNS):
            raise rf.error("not_reported", f"expected column names out of {', '.join(COLUMNS)}")
        config = folder / f"{key}.yaml"
        if not config.is_file():
            raise rf.error("key", f"no config {config.name} in {folder}")
        rows.append(Row(key, parts[0], parts[1], parts[2], config, rf.str("configuration"),
                        rf.str("planner"), dict(zip(COLUMNS, values)), not_reported))
    if len({r.key for r in rows}) != len(rows):
        raise f.error("rows", "two rows share a key")
    return rows


def select_rows(rows: list[Row], patterns: list[str] | None) -> list[Row]:
    """The rows whose key matches one of ``patterns`` (globs: ``fetch-L_q-*``), in grid order."""
    if not patterns:
        return list(rows)
    for p in patterns:
        if not any(fnmatch.fnmatchcase(r.key, p) for r in rows):
            raise UserError(f"--rows: {p!r} matches no row; rows: {', '.join(r.key for r in rows)}")
    return [r for r in rows if any(fnmatch.fnmatchcase(r.key, p) for p in patterns)]


# ----------------------------------------------------------------------------- running
@dataclass
class GridSettings:
    """How a grid runs: one scale for every budget, where it goes, on what."""

    out: Path
    scale: float = 1.0
    iterations: int | None = None        # None: the config's (the paper's schedule)
    across_per_class: int | None = None  # None: every problem of the other classes
    workers: int | None = None
    dask_scheduler: str | None = None
    octomap: bool = True
    seed: int = 0                        # shifts every row's optimizer seed (row_seed)
    collision: str = "mesh"              # the robot's collision model of every row (--collision)

    def __post_init__(self):
        if isinstance(self.scale, bool) or not isinstance(self.scale, (int, float)) \
                or not math.isfinite(self.scale) or self.scale <= 0:
            raise UserError(f"--scale: expected a positive factor, got {self.scale!r}")
        if self.iterations is not None and self.iterations < 1:
            raise UserError(f"--iterations: expected at least 1, got {self.iterations}")
        if self.across_per_class is not None and self.across_per_class < 1:
            raise UserError(f"--across-per-class: expected at least 1, got {self.across_per_class}")
        if self.workers is not None and self.workers < 1:
            raise UserError(f"--workers: expected at least 1, got {self.workers}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise UserError(f"--seed: expected a non-negative integer, got {self.seed!r}")

    def key(self) -> dict[str, Any]:
        """What a finished row's result depends on (besides its config file)."""
        return {"scale": self.scale, "iterations": self.iterations,
                "across_per_class": self.across_per_class, "octomap": self.octomap, "seed": self.seed,
                # only when not meshes, so rows finished before this setting stay finished
                **({"collision": self.collision} if self.collision != "mesh" else {})}


def row_seed(key: str, shift: int = 0) -> int:
    """The optimizer seed of the row ``key``: derived from the key, so rows start from different random
    configurations (with one seed for all, every row's first samples were the same), and stable across
    runs and machines (crc32, not Python's salted ``hash``). ``shift`` moves every row's seed at once."""
    return (zlib.crc32(key.encode()) + shift) % 2**31


def scaled_overrides(config: Path, s: GridSettings, output: Path, key: str | None = None) -> dict[str, Any]:
    """Config overrides: every budget times ``s.scale``, the output under the grid's folder, and (given
    the row's ``key``) the row's own optimizer seed."""
    f = Fields(load_yaml(config), config)
    budgets = dict(f.sub("budgets").data)
    for k in ("min", "max"):
        if isinstance(budgets.get(k), (int, float)) and not isinstance(budgets.get(k), bool):
            budgets[k] = budgets[k] * s.scale
    if s.iterations is not None:
        budgets.pop("min", None)
        budgets["iterations"] = s.iterations
    out: dict[str, Any] = {"budgets": budgets, "output": str(output.resolve())}
    test = f.get("test_budget")
    if isinstance(test, (int, float)) and not isinstance(test, bool):
        out["test_budget"] = test * s.scale
    if key is not None:
        optimizer = f.get("optimizer")
        optimizer = dict(optimizer) if isinstance(optimizer, dict) else {"name": optimizer} if optimizer else {}
        out["optimizer"] = {**optimizer, "seed": row_seed(key, s.seed)}
    if s.workers is not None:
        out["workers"] = s.workers
    if s.dask_scheduler:
        out["executor"] = {"kind": "dask", "scheduler": s.dask_scheduler}
    if s.collision != "mesh":
        out["collision"] = s.collision
    return out


def check_collision(rows: list[Row], s: GridSettings) -> None:
    """``--collision vamp``: refuse in one line, before any row runs, a row VAMP cannot plan."""
    if s.collision != "vamp":
        return
    for row in rows:
        cfg = load_config(row.config, {"collision": s.collision})
        require_vamp(cfg.engine, cfg.problems, cfg.representation, file=str(row.config))


def _write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (a killed grid never leaves half a file), line ends as given."""
    atomic_write_text(path, text, newline="")


def _write_json(path: Path, data: Any) -> None:
    _write_text(path, json.dumps(data, indent=1, default=str))


def finished_row(row: Row, s: GridSettings) -> dict | None:
    """The stored result of a row run with these settings, or None."""
    path = s.out / row.key / ROW_FILE
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None
    if data.get("settings") != s.key() or data.get("config_text") != row.config.read_text():
        return None
    return data


def run_row(row: Row, s: GridSettings, say: Callable[[str], None] = print) -> dict:
    """Optimize + evaluate one row (resuming whatever was stored); its result, also in ``row.json``."""
    done = finished_row(row, s)
    if done is not None:
        say(f"{row.key}: done before, not redone ({s.out / row.key / ROW_FILE})")
        return done
    row_dir = s.out / row.key
    row_dir.mkdir(parents=True, exist_ok=True)
    timing_path = row_dir / "timing.json"
    timing = json.loads(timing_path.read_text()) if timing_path.is_file() else {"sittings": []}
    started = time.time()
    sitting = {"phase_reached": "optimize", "seconds": 0.0}
    timing["sittings"].append(sitting)

    def mark(phase: str) -> None:
        # written at every phase change too, so a sitting killed by SIGKILL keeps a lower bound
        sitting.update(phase_reached=phase, seconds=round(time.time() - started, 1))
        _write_json(timing_path, timing)

    mark("optimize")
    try:
        cfg = load_config(row.config, scaled_overrides(row.config, s, row_dir / "optimize", row.key))
        say(f"{row.key}: optimize {len(cfg.problems)} problem(s), {cfg.loss.name}, budgets "
            f"{cfg.min_budget:g}..{cfg.max_budget:g} s (eta {cfg.eta}, {cfg.brackets} iterations), "
            f"test budget {cfg.test_budget if cfg.test_budget is not None else cfg.max_budget:g} s; "
            f"scale {s.scale:g}")
        summary = run_optimization(cfg, say=say)
        if summary["best"] is None:
            raise UserError(f"{row.key}: no configuration finished at any budget", file=str(cfg.output))
        mark("evaluate")
        best = best_of_run(cfg.output)
        ev = evaluate(cfg, best, within_class=True, across_classes=True, across_per_class=s.across_per_class,
                      octomap=s.octomap, label=row.title, store_dir=row_dir / "evaluate", say=say)
        write_tables([ev], row_dir / "evaluate")
        sitting["finished"] = True
    finally:
        mark(sitting["phase_reached"])
    columns = {}
    for c in ev.columns:
        columns[{"baseline, octomap": "baseline_octomap", "within class": "within_class",
                 "across classes": "across_classes"}.get(c.title, c.title)] = {
            "loss": c.loss if c.loss is None or math.isfinite(c.loss) else "inf",
            "problems": len(c.problems), "failed": c.failed, "missing": c.missing, "invalid": list(c.invalid)}
    result = {
        "key": row.key, "settings": s.key(), "config_text": row.config.read_text(),
        "configuration": best, "description": describe_config(best), "baseline": ev.baseline,
        "loss": cfg.loss.name, "engine": ev.engine, "training_problems": list(cfg.problems),
        "budgets": {"min": cfg.min_budget, "max": cfg.max_budget, "eta": cfg.eta,
                    "iterations": cfg.brackets, "test": ev.budget},
        "optimization_finished": bool(summary.get("finished")),
        "best_training_loss": float(summary["best"]["loss"]),
        "columns": columns, "na_threshold": ev.na_threshold,
        "wall_seconds": round(sum(x["seconds"] for x in timing["sittings"]), 1),
        "sittings": len(timing["sittings"]),
    }
    _write_json(row_dir / ROW_FILE, result)
    return result


@dataclass
class GridRun:
    rows: list[Row]
    settings: GridSettings
    results: dict[str, dict] = field(default_factory=dict)
    command: str = ""


def run_grid(rows: list[Row], s: GridSettings, *, selected: list[Row] | None = None, command: str = "",
             say: Callable[[str], None] = print) -> GridRun:
    """Run (or resume) the ``selected`` rows (default: all); the merged table, of every row of the
    grid with whatever is finished under ``s.out``, is rewritten after each row."""
    s.out.mkdir(parents=True, exist_ok=True)
    grid = GridRun(rows, s, command=command)
    for row in rows:           # what earlier sittings finished shows in the table from the start
        done = finished_row(row, s)
        if done is not None:
            grid.results[row.key] = done
    write_merged(grid)
    todo = rows if selected is None else selected
    for i, row in enumerate(todo, 1):
        say(f"== row {i}/{len(todo)}: {row.key}")
        grid.results[row.key] = run_row(row, s, say)
        write_merged(grid)
    return grid


# ----------------------------------------------------------------------------- the merged table
def _ours(result: dict | None, column: str) -> float | None:
    if result is None:
        return None
    v = result["columns"].get(column, {}).get("loss")
    return math.inf if v == "inf" else v


def _invalid(result: dict | None, column: str, out: Path) -> list[str]:
    """Problems of a column whose start or goal is in collision in its representation.

    Rows written before ``row.json`` kept this are read from the row's own
    evaluation table (``<out>/<key>/evaluate/table1.json``)."""
    if result is None:
        return []
    col = result["columns"].get(column, {})
    if "invalid" in col:
        return list(col["invalid"])
    path = out / result["key"] / "evaluate" / "table1.json"
    if not path.is_file():
        return []
    title = TITLES[column]
    for ev in json.loads(path.read_text()):
        if title in ev.get("columns", {}):
            return list(ev["columns"][title].get("invalid_start_or_goal", []))
    return []


def _paper(row: Row, column: str) -> float | None:
    """The published value; N/A (null) reads as +inf (over the N/A threshold or timed out)."""
    if column in row.not_reported:
        return None
    v = row.published[column]
    return math.inf if v is None else float(v)


def _na(v: float | None, threshold: float) -> float | None:
    return None if v is None else (math.inf if v > threshold else v)


def _less(a: float | None, b: float | None) -> bool | None:
    """a < b, with N/A = +inf; None when either is unknown or both are N/A."""
    if a is None or b is None or (math.isinf(a) and math.isinf(b)):
        return None
    return a < b


def agreement(row: Row, result: dict | None, threshold: float = NA_THRESHOLD) -> dict[str, tuple]:
    """(ours, paper, agrees) for each question; None = cannot tell (not run, not reported, both N/A).

    - ``optimized < baseline``: on the training problems;
    - ``planner family``: the winning planner's family (:data:`FAMILIES`);
    - ``octomap``: optimized < baseline on the octomap versions too;
    - ``other classes``: within class and across classes both not N/A (the
      paper's reading: N/A means the configuration timed out there).
    """
    ours = {c: _na(_ours(result, c), threshold) for c in COLUMNS}
    paper = {c: _na(_paper(row, c), threshold) for c in COLUMNS}

    def generalizes(v):
        if v["within_class"] is None or v["across_classes"] is None:
            return None
        return math.isfinite(v["within_class"]) and math.isfinite(v["across_classes"])

    out = {}
    pairs = {
        "optimized < baseline": (_less(ours["optimized"], ours["baseline"]),
                                 _less(paper["optimized"], paper["baseline"])),
        "planner family": (planner_family(result["configuration"]["planner"]) if result else None,
                           planner_family(row.paper_planner)),
        "octomap": (_less(ours["octomap"], ours["baseline_octomap"]),
                    _less(paper["octomap"], paper["baseline_octomap"])),
        "other classes": (generalizes(ours), generalizes(paper)),
    }
    for name, (a, b) in pairs.items():
        out[name] = (a, b, None if a is None or b is None else a == b)
    return out


def _fmt(v: float | None, threshold: float = NA_THRESHOLD) -> str:
    if v is None:
        return "–"
    return format_loss(v, threshold)


def _ratio(base: float | None, opt: float | None, threshold: float = NA_THRESHOLD) -> str:
    base, opt = _na(base, threshold), _na(opt, threshold)
    if base is None or opt is None or not math.isfinite(base) or not math.isfinite(opt) or opt <= 0:
        return "–"
    return f"{base / opt:.2f}"


def _yes(v) -> str:
    return "–" if v is None else ("yes" if v is True else "no" if v is False else str(v))


def _agree_cell(a, b, agrees) -> str:
    verdict = "–" if agrees is None else ("agrees" if agrees else "DISAGREES")
    return f"{verdict} ({_yes(a)} / {_yes(b)})"


MD_HEADER = (["robot, loss", "problem class", "optimized planner configuration (ours; paper)"]
             + [f"{TITLES[c]}" for c in COLUMNS] + ["baseline / optimized"]
             + ["optimized < baseline", "planner family", "octomap", "other classes"])


def merged_rows(grid: GridRun) -> list[dict]:
    """One dict per row: ours and the paper's values, ratios, agreement (what both tables show)."""
    out = []
    for row in grid.rows:
        r = grid.results.get(row.key)
        threshold = r["na_threshold"] if r else NA_THRESHOLD
        ours = {c: _ours(r, c) for c in COLUMNS}
        paper = {c: _paper(row, c) for c in COLUMNS}
        invalid = {c: _invalid(r, c, grid.settings.out) for c in COLUMNS}
        out.append({"row": row, "result": r, "ours": ours, "paper": paper, "threshold": threshold,
                    "invalid": invalid,
                    "ratio": (_ratio(ours["baseline"], ours["optimized"], threshold),
                              _ratio(paper["baseline"], paper["optimized"])),
                    "agreement": agreement(row, r, threshold)})
    return out


def markdown(grid: GridRun, merged: list[dict] | None = None) -> str:
    """The merged table; ``merged`` is :func:`merged_rows` of ``grid`` if already computed."""
    lines = ["| " + " | ".join(MD_HEADER) + " |",
             "| " + " | ".join(["---"] * 3 + ["---:"] * (len(COLUMNS) + 1) + ["---"] * 4) + " |"]
    group = None
    for m in merged if merged is not None else merged_rows(grid):
        row, r, t = m["row"], m["result"], m["threshold"]
        cells = [f"**{row.group}**" if row.group != group else "", row.title,
                 f"{r['description'] if r else '(not run)'}; *{row.paper_configuration}*"]
        group = row.group
        for c in COLUMNS:
            mark = f"†{len(m['invalid'][c])}" if m["invalid"][c] else ""
            cells.append(f"{_fmt(m['ours'][c], t)}{mark} "
                         f"({'n.r.' if c in row.not_reported else _fmt(m['paper'][c])})")
        cells.append(f"{m['ratio'][0]} ({m['ratio'][1]})")
        cells += [_agree_cell(*m["agreement"][k]) for k in
                  ("optimized < baseline", "planner family", "octomap", "other classes")]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def notes(grid: GridRun, merged: list[dict] | None = None) -> list[str]:
    s = grid.settings
    merged = merged if merged is not None else merged_rows(grid)
    done = [grid.results[r.key] for r in grid.rows if r.key in grid.results]
    out = [f"Each cell: ours (the paper's). N/A: a loss over {NA_THRESHOLD:g} or a failed/timed-out test job, as in "
           "the paper; n.r.: not reported by the paper; –: not run or cannot tell. Agreement columns: "
           "verdict (ours / paper); see `hyperplan.experiments.table1.agreement` for the four questions."]
    marked = [(m["row"].key, c, v) for m in merged for c, v in m["invalid"].items() if v]
    if marked:
        out.append("†k: k of the column's problems have a start or goal in collision in that representation "
                   "(no run of any planner can succeed there; they count as unsolved, for both configurations "
                   "alike): " + "; ".join(f"{key} {TITLES[c]}: {', '.join(v)}" for key, c, v in marked) + ".")
    if s.scale != 1:
        out.append(f"SCALED RUN: every budget (training and test) is the paper's times {s.scale:g}; "
                   "these are not the paper's budgets and the values are not comparable in absolute terms.")
    else:
        out.append("Budgets: the paper's (the 2021 code's schedule and test budgets).")
    if s.iterations is not None:
        out.append(f"Schedule changed: {s.iterations} Hyperband iterations instead of the config's "
                   "(min budget = max / 3^iterations); not the paper's schedule.")
    out.append("Across classes: " + ("every other problem of the robot" if s.across_per_class is None else
               f"the first {s.across_per_class} problem(s) of each class folder (a sample; "
               "training problems excluded)") + ". Within class: every other problem of the training folders.")
    for r in done:
        b = r["budgets"]
        out.append(f"{r['key']}: {r['loss']}, {r['engine']} engine, training budgets {b['min']:.4g}..{b['max']:.4g} s "
                   f"({b['iterations']} iterations), test {b['test']:.4g} s, baseline "
                   f"{r['baseline'].get('planner')}, wall {r['wall_seconds']:.0f} s in {r['sittings']} sitting(s)"
                   + ("" if r.get("optimization_finished") else ", optimization NOT finished"))
    out.append(f"{len(done)} of {len(grid.rows)} rows done; total wall time of the done rows "
               f"{sum(r['wall_seconds'] for r in done):.0f} s; machine: {platform.machine()}, "
               f"{os.cpu_count()} CPU(s), {platform.system()} {platform.release()}.")
    if grid.command:
        out.append(f"Command: `{grid.command}`")
    return out


CSV_HEADER = (["key", "robot", "loss", "problem class", "configuration", "paper configuration"]
              + [f"{c}" for c in COLUMNS] + [f"paper {c}" for c in COLUMNS]
              + ["baseline/optimized", "paper baseline/optimized"]
              + [f"{k} {w}" for k in ("optimized<baseline", "planner family", "octomap", "other classes")
                 for w in ("ours", "paper", "agrees")]
              + ["scale", "test budget", "wall seconds", "start or goal in collision"])


def csv_rows(grid: GridRun, merged: list[dict] | None = None) -> list[list[Any]]:
    rows = []
    for m in merged if merged is not None else merged_rows(grid):
        row, r, t = m["row"], m["result"], m["threshold"]
        vals = [row.key, row.robot, row.loss, row.title, r["description"] if r else "",
                row.paper_configuration]
        vals += [_fmt(m["ours"][c], t) for c in COLUMNS]
        vals += ["n.r." if c in row.not_reported else _fmt(m["paper"][c]) for c in COLUMNS]
        vals += list(m["ratio"])
        for k in ("optimized < baseline", "planner family", "octomap", "other classes"):
            vals += [_yes(x) for x in m["agreement"][k]]
        vals += [grid.settings.scale, r["budgets"]["test"] if r else "", r["wall_seconds"] if r else "",
                 "; ".join(f"{c}: {' '.join(v)}" for c, v in m["invalid"].items() if v)]
        rows.append(vals)
    return rows


def write_merged(grid: GridRun) -> dict[str, Path]:
    out = grid.settings.out
    merged = merged_rows(grid)      # once: it reads older rows' evaluation tables from disk
    md = out / "table1.md"
    _write_text(md, "# Table I: ours beside the paper's\n\n" + markdown(grid, merged) + "\n"
                + "".join(f"- {n}\n" for n in notes(grid, merged)))
    path = out / "table1.csv"
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(CSV_HEADER)
    w.writerows(csv_rows(grid, merged))
    _write_text(path, buf.getvalue())
    return {"markdown": md, "csv": path}
