"""A results store as OMPL benchmark logs (what ``ompl_benchmark_statistics.py`` reads).

OMPL's Benchmark class writes one log per experiment; its script turns logs
into the SQLite database Planner Arena (plannerarena.org) plots. We write one
experiment (one ``.log`` file) per (problem, budget) and, inside it, one planner entry per
configuration, holding every run record of that configuration on that
problem at that budget (all evaluations of it pooled).

Run properties carry OMPL's names (Benchmark.cpp), so Planner Arena's plots
of ``time``, ``solved``, ``solution length`` ... read as they do for OMPL's
own benchmarks:

=====================================  =============================================
``time REAL``                          planning time of the run, s
``solved BOOLEAN``                     exact solution (OMPL: haveExactSolutionPath)
``approximate solution BOOLEAN``       1 for an approximate path, 0 for an exact one
``solution difference REAL``           distance from the path's end to the goal
``solution length REAL``               path length
``simplified solution length REAL``    after simplification (runs that simplified)
``status ENUM``                        OMPL's PlannerStatus value (enum ``status``)
``collision checks INTEGER``           HyperPlan's own: state validity checks
=====================================  =============================================

A run record's status maps onto PlannerStatus: exact -> Exact solution,
approximate -> Approximate solution, timeout -> Timeout, crash -> Crash,
invalid_start / invalid_goal -> Invalid start / Invalid goal. An evaluation
that ended CRASHED, TIMEOUT or MEMOUT without a record for a problem adds one
run with status Crash (Timeout for TIMEOUT) there, so failures count.
Best cost over time, when recorded, becomes the progress properties
``time REAL`` and ``best cost REAL``. The octomap jobs of an ``evaluate``
store are experiments of their own (``<problem>_octomap_<resolution>``).

The time limit of an experiment is the budget t per problem; in ``speed``
mode a worker re-plans until t is used, so one planner entry holds all those
runs (the first with the whole of t, the later ones with what was left).
"""

from __future__ import annotations

import json
import math
import socket
import time
from collections import defaultdict
from pathlib import Path
from typing import Any, Iterable

from .. import __version__
from ..errors import UserError
from ..experiments.evaluate import job_representation
from ..storage.store import open_store

#: OMPL's PlannerStatus names, in enum order (ompl/base/PlannerStatus.h).
PLANNER_STATUS = ("Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout",
                  "Approximate solution", "Exact solution", "Crash", "Abort", "Infeasible")
_STATUS_VALUE = {"invalid_start": 1, "invalid_goal": 2, "timeout": 4, "approximate": 5, "exact": 6, "crash": 7}

#: (OMPL property, type) in the order written.
RUN_PROPERTIES = (
    ("approximate solution", "BOOLEAN"),
    ("collision checks", "INTEGER"),
    ("simplified solution length", "REAL"),
    ("solution difference", "REAL"),
    ("solution length", "REAL"),
    ("solved", "BOOLEAN"),
    ("status", "ENUM"),
    ("time", "REAL"),
)


def _num(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    v = float(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf"
    return repr(v)


def _run_values(rec: dict[str, Any]) -> dict[str, Any]:
    status = rec["status"]
    has_path = status in ("exact", "approximate") and rec.get("length") is not None
    return {
        "approximate solution": (status == "approximate") if has_path else None,
        "collision checks": rec.get("checks"),
        "simplified solution length": rec.get("simplified_length") if has_path else None,
        "solution difference": rec.get("goal_distance") if has_path else None,
        "solution length": rec.get("length") if has_path else None,
        "solved": status == "exact",
        "status": _STATUS_VALUE.get(status, 0),
        "time": rec.get("time"),
    }


def _failure_record(problem: str, status: str, budget: float) -> dict[str, Any]:
    return {"problem": problem, "run": 0, "status": "timeout" if status == "TIMEOUT" else "crash",
            "time": budget, "length": None, "simplified_length": None, "goal_distance": None,
            "cost_over_time": [], "checks": 0}


def _config_key(config: dict[str, Any]) -> str:
    return json.dumps(config, sort_keys=True, default=str)


def planner_name(config: dict[str, Any], index: int, n_same: int) -> str:
    """``geometric_BKPIECE1`` (OMPL's own naming), numbered when one planner has several configurations."""
    base = f"geometric_{config.get('planner', 'unknown')}"
    return base if n_same == 1 else f"{base}_{index}"


def _safe_name(text: str) -> str:
    return "".join(c if not c.isspace() else "_" for c in text)


def collect(results: Iterable[dict[str, Any]], problems: list[str] | None = None) -> dict:
    """``{(problem, budget): {config_key: (config, [records])}}`` from store results.

    The octomap jobs of an evaluate store are experiments of their own: the
    problem is named ``<problem>@octomap@<resolution>``."""
    experiments: dict[tuple[str, float], dict[str, tuple[dict, list]]] = defaultdict(dict)
    for r in results:
        config = dict(r["config"])
        key = _config_key(config)
        variant = job_representation(str(r.get("job_id", "")))
        suffix = f"@{variant}" if variant else ""
        seen = set()
        for rec in r.get("records") or []:
            seen.add(rec["problem"])
            experiments[(rec["problem"] + suffix, float(r["budget"]))].setdefault(key, (config, []))[1].append(rec)
        if r["status"] != "SUCCESS":
            expected = set(problems or []) | set((r.get("per_problem_losses") or {}))
            for pid in sorted(expected - seen):
                entry = experiments[(pid + suffix, float(r["budget"]))].setdefault(key, (config, []))
                entry[1].append(_failure_record(pid, r["status"], float(r["budget"])))
    return experiments


def write_logs(experiments: dict, out_dir: Path, *, setup: str, seed: int = 0, memory_mb: float = 0.0,
               host: str | None = None, started: float | None = None) -> list[Path]:
    """One log file per experiment in ``out_dir`` (OMPL's script reads one experiment per file)."""
    if not experiments:
        raise UserError("the store has no finished evaluation with run records: nothing to export")
    host = _safe_name(host or socket.gethostname() or "UNKNOWN")
    date = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(started or time.time()))
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot make the log folder: {exc.strerror}", file=str(out_dir)) from None
    written = []
    for (problem, budget), configs in sorted(experiments.items()):
        lines: list[str] = []
        name = f"{_safe_name(problem).replace('/', '_').replace('@', '_')}_t{budget:g}s"
        per_planner = defaultdict(list)
        for config, _ in configs.values():
            per_planner[config.get("planner")].append(config)
        counts = {p: len(cs) for p, cs in per_planner.items()}
        index: dict[str, int] = defaultdict(int)
        total = sum(float(rec.get("time") or 0.0) for _, recs in configs.values() for rec in recs)
        lines += [f"HyperPlan version {__version__}",
                  f"Experiment {name}",
                  "0 experiment properties",
                  f"Running on {host}",
                  f"Starting at {date}",
                  "<<<|", f"problem {problem}, time budget {budget:g} s per problem", *setup.splitlines(), "|>>>",
                  f"{seed} is the random seed",
                  f"{budget:.12g} seconds per run",
                  f"{float(memory_mb)!r} MB per run",
                  f"{max(len(recs) for _, recs in configs.values())} runs per planner",
                  f"{total!r} seconds spent to collect the data",
                  "1 enum type",
                  "|".join(("status", *PLANNER_STATUS)),
                  f"{len(configs)} planners"]
        for config, recs in configs.values():
            planner = config.get("planner")
            index[planner] += 1
            params = {k: v for k, v in config.items() if k != "planner"}
            lines.append(planner_name(config, index[planner], counts[planner]))
            lines.append(f"{len(params)} common properties")
            lines += [f"{k} = {_num(v) if not isinstance(v, str) else v}" for k, v in sorted(params.items())]
            lines.append(f"{len(RUN_PROPERTIES)} properties for each run")
            lines += [f"{name} {kind}" for name, kind in RUN_PROPERTIES]
            recs = sorted(recs, key=lambda rec: rec.get("run", 0))
            lines.append(f"{len(recs)} runs")
            for rec in recs:
                values = _run_values(rec)
                lines.append("".join(f"{_num(values[name])}; " for name, _ in RUN_PROPERTIES))
            if any(rec.get("cost_over_time") for rec in recs):
                lines += ["2 progress properties for each run", "time REAL", "best cost REAL", f"{len(recs)} runs"]
                for rec in recs:
                    lines.append("".join(f"{_num(t)},{_num(c)},;" for t, c in rec.get("cost_over_time") or []))
            lines.append(".")
        path = out_dir / f"{name}.log"
        path.write_text("\n".join(lines) + "\n")
        written.append(path)
    return written


def export_store(run_dir: str | Path, out: str | Path | None = None) -> tuple[Path, list[Path]]:
    """Write ``run_dir``'s store as OMPL benchmark logs; returns (folder, log files)."""
    run_dir = Path(run_dir)
    with open_store(run_dir) as store:
        cfg = store.config
        results = store.results()
    problems = _problem_ids(cfg, results)
    engine = cfg.get("engine", "?") if isinstance(cfg, dict) else "?"
    setup = f"HyperPlan results store {run_dir.resolve()}, engine {engine}"
    seed = 0
    if isinstance(cfg, dict) and isinstance(cfg.get("optimizer"), dict):
        seed = int(cfg["optimizer"].get("seed") or 0)
    memory = float(cfg.get("memory_limit_mb") or 0.0) if isinstance(cfg, dict) else 0.0
    folder = Path(out) if out else run_dir / "ompl_benchmark"
    return folder, write_logs(collect(results, problems), folder, setup=setup, seed=seed, memory_mb=memory)


def _problem_ids(cfg: Any, results: list[dict[str, Any]]) -> list[str]:
    """The problems every evaluation of an optimize run plans (for failed ones without records).

    An optimize run plans all its problems in every job: when the problems seen
    in the records are as many as the run's config lists, those are they.
    Other stores (evaluate's, benchmark's) give [] and failures count only
    where a record arrived.
    """
    listed = cfg.get("problems") if isinstance(cfg, dict) else None
    seen = sorted({rec["problem"] for r in results for rec in r.get("records") or []})
    return seen if isinstance(listed, list) and len(listed) == len(seen) else []
