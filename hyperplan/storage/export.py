"""The evaluations of a store as a CSV file (``evaluations.csv``)."""

from __future__ import annotations

import csv
import io
import json
import os
from typing import Any, Mapping

from hyperplan.fsio import atomic_write_text
from hyperplan.storage.fingerprint import MISSING
from hyperplan.storage.store import Store

#: Fixed CSV columns, before the parameters and the per-problem losses.
CSV_FIXED = ("job_id", "iteration", "bracket", "rung", "budget", "status", "loss",
             "wall_time", "worker", "engine", "ompl_version")


def write_csv(store: Store, path: str | os.PathLike) -> int:
    """Write all finished evaluations of ``store`` to ``path``, one row each; returns the row count.

    Columns: job_id, iteration, bracket, rung, budget, status, loss,
    wall_time, worker, engine, ompl_version (what the worker said it planned
    with; blank when no worker started); then every configuration parameter (the union over
    all configurations, in order of first appearance; nested dicts as
    dotted names; a parameter named like a fixed column becomes
    ``config.<name>``), blank where inactive; then ``loss[<problem>]`` for
    every problem. Written to a temporary file and renamed into place.
    """
    rows = store.results(include_records=False)
    params: dict[str, None] = {}
    problems: dict[str, None] = {}
    flat_rows = []
    for r in rows:
        for key in ("engine", "ompl_version"):
            r[key] = (r["timings"] or {}).get(key)
        flat = _flatten(r["config"])
        flat_rows.append(flat)
        for k in flat:
            params.setdefault(k, None)
        for k in r["per_problem_losses"] or {}:
            problems.setdefault(k, None)
    reserved = set(CSV_FIXED) | {f"loss[{p}]" for p in problems}
    param_cols = {k: (f"config.{k}" if k in reserved else k) for k in params}
    header = [*CSV_FIXED, *param_cols.values(), *(f"loss[{p}]" for p in problems)]

    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(header)
    for r, flat in zip(rows, flat_rows):
        per = r["per_problem_losses"] or {}
        w.writerow([*(_cell(r[c]) for c in CSV_FIXED),
                    *(_cell(flat.get(k, MISSING)) for k in params),
                    *(_cell(per.get(p, MISSING)) for p in problems)])
    atomic_write_text(path, buf.getvalue(), encoding="utf-8", newline="")
    return len(rows)


def _flatten(config: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in config.items():
        name = f"{prefix}{k}"
        if isinstance(v, Mapping) and v:
            out.update(_flatten(v, name + "."))
        else:
            out[name] = v
    return out


def _cell(value: Any) -> str:
    if value is MISSING or value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, dict)):
        return json.dumps(value)
    return str(value)
