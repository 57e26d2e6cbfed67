"""Do two runs' stores hold the same schedule? Configurations, budgets, brackets and losses, in order.

    python benchmarks/same_schedule.py RUN_A RUN_B

Made for comparing a run before and after a change that should not change what the optimizer does
(e.g. moving modules): run the same config with ``--deterministic`` on both sides (losses from check
counts, not wall time), then compare. Prints one line per difference and a summary; exit 1 if any.
Losses compare to a relative 1e-9; wall times and workers are not compared.
"""

from __future__ import annotations

import argparse
import math
import sys

from hyperplan.storage.store import open_store

#: what an evaluation's place in the schedule is; the loss and status are what it scored
SCHEDULE_KEYS = ("job_id", "config", "budget", "iteration", "bracket", "rung")


def schedule(run_dir: str) -> list[dict]:
    """The finished evaluations of a run in the order they were asked."""
    with open_store(run_dir, readonly=True) as store:
        rows = store.results(include_records=False)
    return sorted(rows, key=lambda r: r["ask_seq"])


def same_loss(a: float | None, b: float | None) -> bool:
    if a is None or b is None:
        return a is b
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=0.0)


def differences(a: list[dict], b: list[dict]) -> list[str]:
    out = []
    if len(a) != len(b):
        out.append(f"evaluations: {len(a)} against {len(b)}")
    for i, (ra, rb) in enumerate(zip(a, b)):
        for key in SCHEDULE_KEYS:
            if ra[key] != rb[key]:
                out.append(f"#{i + 1} {key}: {ra[key]!r} against {rb[key]!r}")
        if ra["status"] != rb["status"]:
            out.append(f"#{i + 1} status: {ra['status']} against {rb['status']}")
        if not same_loss(ra["loss"], rb["loss"]):
            out.append(f"#{i + 1} loss: {ra['loss']!r} against {rb['loss']!r}")
        pa, pb = ra["per_problem_losses"] or {}, rb["per_problem_losses"] or {}
        if set(pa) != set(pb) or not all(same_loss(pa[k], pb[k]) for k in pa):
            out.append(f"#{i + 1} per-problem losses differ")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_a")
    ap.add_argument("run_b")
    args = ap.parse_args(argv)
    a, b = schedule(args.run_a), schedule(args.run_b)
    diff = differences(a, b)
    for line in diff:
        print(line)
    budgets = sorted({r["budget"] for r in a})
    print(f"{len(a)} and {len(b)} evaluations at budgets {', '.join(f'{x:g}' for x in budgets)} s: "
          + ("the same schedule, statuses and losses" if not diff else f"{len(diff)} difference(s)"))
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
