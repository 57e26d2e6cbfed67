"""``hyperplan status RUN_DIR``: what a running or finished run's store says, read-only.

Works on every store HyperPlan writes (``optimize``'s, ``evaluate``'s,
``benchmark``'s): progress against the schedule when the stored config
gives one, the incumbent, counts per planner and status, and the failures
with their messages. It opens the store read-only, so it can run beside
the optimizer at any time.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from ..optimizers.base import is_repeat
from ..optimizers.hyperband import hyperband_schedule
from .store import EVAL_STATUSES, open_store


def scheduled_jobs(config: dict[str, Any]) -> int | None:
    """How many evaluations the stored run will make in all, when its config says (else None)."""
    if config.get("kind") == "benchmark":
        return len(config.get("configs") or {}) * len(config.get("problems") or []) * int(config.get("runs") or 0)
    budgets, optimizer = config.get("budgets"), config.get("optimizer")
    if not isinstance(budgets, dict) or not isinstance(optimizer, dict) or "kind" in config:
        return None
    if optimizer.get("name") == "random":
        return optimizer.get("n_configs")
    try:
        brackets = hyperband_schedule(float(budgets["min"]), float(budgets["max"]), int(budgets.get("eta", 3)),
                                      optimizer.get("brackets"))
    except (KeyError, TypeError, ValueError):
        return None
    return sum(sum(b.n) for b in brackets)


def read_status(run_dir: str | Path) -> dict[str, Any]:
    with open_store(run_dir) as store:
        config = store.config
        results = store.results(include_records=False)
        pending = store.pending()
        best = store.best() if config.get("kind") is None else None
        invalid = store.invalid_problems()
    per_planner: dict[str, Counter] = defaultdict(Counter)
    for r in results:
        per_planner[str(r["config"].get("planner", "?"))][r["status"]] += 1
    failures = [{"job_id": r["job_id"], "status": r["status"], "planner": r["config"].get("planner"),
                 "budget": r["budget"], "message": (r.get("timings") or {}).get("message", "")}
                for r in results if r["status"] != "SUCCESS"]
    return {"kind": config.get("kind") or "optimize", "finished": len(results), "pending": len(pending),
            "repeats": sum(is_repeat(r["job_id"]) for r in results),
            "scheduled": scheduled_jobs(config), "best": best, "per_planner": dict(per_planner),
            "failures": failures, "invalid": invalid, "budget_done": sum(r["budget"] for r in results),
            "wall_time": sum(r["wall_time"] or 0.0 for r in results)}


def format_status(run_dir: str | Path, s: dict[str, Any], max_failures: int = 10) -> list[str]:
    total = f" of {s['scheduled']}" if s["scheduled"] else ""
    # confirmation repeats come on top of the schedule (optimizers.base)
    n = s.get("repeats", 0)
    repeats = f" and {n} confirmation repeat{'s' if n != 1 else ''}" if n else ""
    done = s["finished"] - s.get("repeats", 0)
    lines = [f"{run_dir}: {s['kind']} store, {done}{total} evaluations finished{repeats}, "
             f"{s['pending']} asked and not finished (running now, or cut off if the run was stopped)",
             f"  budgets of the finished evaluations: {s['budget_done']:.1f} s in all; "
             f"worker wall time {s['wall_time']:.1f} s"]
    if s["best"] is not None:
        b = s["best"]
        params = ", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in b["config"].items() if k != "planner")
        over = f" (mean of {b['evaluations']} evaluations)" if b.get("evaluations", 1) > 1 else ""
        lines.append(f"  incumbent: {b['config'].get('planner')}({params}) loss {b['loss']:.4g}{over} "
                     f"at {b['budget']:g} s ({b['job_id']})")
    if s["per_planner"]:
        statuses = [st for st in EVAL_STATUSES if any(c[st] for c in s["per_planner"].values())]
        lines.append("  evaluations per planner and status:")
        for planner, counts in sorted(s["per_planner"].items(), key=lambda kv: -sum(kv[1].values())):
            lines.append(f"    {planner:16s} " + "  ".join(f"{st} {counts[st]}" for st in statuses))
    if s["failures"]:
        lines.append(f"  failures ({len(s['failures'])}, last {min(max_failures, len(s['failures']))}):")
        for f in s["failures"][-max_failures:]:
            msg = f": {f['message']}" if f["message"] else ""
            lines.append(f"    {f['job_id']} {f['planner']} t={f['budget']:g}s {f['status']}{msg}")
    invalid = s.get("invalid") or []
    if invalid:
        problems = sorted({p for _, p, _ in invalid})
        jobs = len({j for j, _, _ in invalid})
        lines.append(f"  not plannable: {len(problems)} problem(s) with the start or goal in collision, in {jobs} "
                     f"job(s) ({', '.join(problems[:5])}{', ...' if len(problems) > 5 else ''}); their losses "
                     "are penalties, not measurements (an octomap can cover a start that the meshes leave free)")
    if not s["failures"]:
        lines.append("  failures: no job failed, but the problems above could not be planned" if invalid
                     else "  failures: none")
    return lines
