"""``hyperplan planners [PLANNER...]``: an engine's planners, their parameters and projections.

The names are those ``--param NAME=VALUE``, best.yaml and search spaces use.
The registry comes from a child process (as everywhere in the CLI), so this
process loads no OMPL.
"""

from __future__ import annotations

import json
import math
from typing import Any

from ..engines import ENGINES
from ..engines.describe import engine_info, engine_registry


def register(sub) -> None:
    p = sub.add_parser("planners")
    p.add_argument("planners", nargs="*", metavar="PLANNER",
                   help="only these planners (default: every planner of the engine)")
    p.add_argument("--engine", default="auto", choices=list(ENGINES),
                   help="whose planners: native (our C++ extension over the system's OMPL), python "
                        "(the ompl wheel), auto = native when built (default)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the listing")
    p.set_defaults(func=run)


def _value(v: Any) -> Any:
    """A default or bound as JSON has it: infinities as the strings inf and -inf."""
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else "-inf"
    return v


def _show(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def suggested_range(text: str) -> tuple[float, float] | None:
    """(low, high) of OMPL's range suggestion "low:step:high" or "low:high"; None for "0,1" or none."""
    parts = text.split(":")
    if len(parts) not in (2, 3):
        return None
    try:
        return float(parts[0]), float(parts[-1])
    except ValueError:
        return None


def bounds(p) -> str:
    """The values ``--param`` accepts: choices, or the closed interval (open towards infinity)."""
    if p.type == "choice":
        return "|".join(p.choices)
    if p.type == "bool":
        return "true|false"
    if p.low is None and p.high is None:
        return "any"
    return p.bounds_text()


def listing(registry, names: list[str]) -> dict:
    planners = []
    for name in names:
        spec = registry.get(name)
        params = []
        for p in spec.params.values():
            entry = {"name": p.name, "type": p.type, "default": _value(p.default),
                     "low": _value(p.low), "high": _value(p.high)}
            if p.choices:
                entry["choices"] = list(p.choices)
            if p.suggested:
                entry["ompl_range"] = p.suggested
            if p.inert:
                entry["inert"] = True
            params.append(entry)
        planners.append({"name": name, "projection": spec.projection, "optimizing": spec.optimizing,
                         "params": params})
    return {"engine": registry.engine, "planners": planners}


def lines(registry, names: list[str], ompl_version: str) -> list[str]:
    out = [f"{registry.engine} engine (OMPL {ompl_version}): {len(names)} planner(s); "
           "--param NAME=VALUE takes these names"]
    for name in names:
        spec = registry.get(name)
        notes = [n for n, on in (("takes a projection", spec.projection),
                                 ("optimizing", spec.optimizing)) if on]
        out.append("")
        out.append(name + (f" ({', '.join(notes)})" if notes else ""))
        if not spec.params:
            out.append("  (no parameters)")
            continue
        rows = []
        for p in spec.params.values():
            hint = suggested_range(p.suggested)
            rows.append((p.name, p.type, _show(p.default), bounds(p),
                         "ignored by OMPL (its setter keeps the default)" if p.inert else
                         f"OMPL suggests {hint[0]:g}..{hint[1]:g}" if hint else ""))
        widths = [max(len(r[i]) for r in rows) for i in range(5)]
        for r in rows:
            out.append("  " + "  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    out.append("")
    out.append("columns: name, type, default (what OMPL's planner reports before setup: a range of 0 is "
               "derived from the state space at setup, a max_nearest_neighbors of 0 is PRM's own k), "
               "accepted values, OMPL's suggested range (a hint, not a limit)")
    return out


def run(args) -> int:
    registry = engine_registry(args.engine)
    names = args.planners or registry.names()
    for name in names:
        registry.get(name)   # an unknown name is a UserError listing the valid ones
    if args.json:
        print(json.dumps({**listing(registry, names), **engine_info(args.engine)}))
        return 0
    for line in lines(registry, names, engine_info(args.engine)["ompl_version"]):
        print(line)
    return 0
