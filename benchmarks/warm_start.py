"""Warm start against cold start on the tabular benchmark (Fetch Shelf, the quickstart's problems).

For each seed: an earlier BOHB run (seed + 1000, the full schedule) on a
source table, then two BOHB runs on the target table with the same seed,
one cold and one warm-started from the earlier run's results
(:func:`hyperplan.optimizers.warm_start.from_results`, the same code that
reads a store). Sources:

* ``fetch-box``: the same robot, the Box class (the paper's curriculum: Box before Shelf);
* ``baxter-box``: another robot;
* ``unrelated``: the Shelf table with its records shuffled among the
  configurations (losses that say nothing about the configurations).

Reported: evaluations and planner-seconds until the incumbent's regret is
at most ``--target`` (runs that never get there count their whole length
and are counted as misses), the regret after the first 13 evaluations (the
first bracket), and the final regret; paired Wilcoxon warm vs cold.

Run: ``nice -n 10 python benchmarks/warm_start.py --seeds 50``
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from hyperplan.optimizers.warm_start import from_results  # noqa: E402
from optsuite.drivers import run_ours, trace  # noqa: E402
from optsuite.tabular import Tabular  # noqa: E402


def reach(tr, target):
    """(evaluations, cost) until the regret is <= target; None when never."""
    for k, (cost, regret) in enumerate(tr):
        if regret <= target:
            return k + 1, cost
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--iterations", type=int, default=12)
    ap.add_argument("--target", type=float, default=0.5, help="regret to reach, seconds of L_q (default 0.5)")
    ap.add_argument("--cache", type=Path, default=ROOT / "benchmarks" / ".cache" / "warm_start.jsonl")
    args = ap.parse_args(argv)
    target = Tabular("fetch-shelf")
    sources = {"fetch-box": Tabular("fetch-box"), "baxter-box": Tabular("baxter-box"),
               "unrelated": Tabular("fetch-shelf", shuffle_seed=1)}
    settings = {"min_budget": target.min_budget, "max_budget": target.max_budget, "eta": 3,
                "iterations": args.iterations}
    ladder = sorted({target.min_budget * 3 ** k for k in range(3)})
    done = {}
    if args.cache.exists():
        for line in args.cache.read_text().splitlines():
            r = json.loads(line)
            done[(r["source"], r["seed"])] = r
    args.cache.parent.mkdir(parents=True, exist_ok=True)
    with open(args.cache, "a") as fh:
        for seed in range(args.seeds):
            for name, source in [("cold", None), *sources.items()]:
                if (name, seed) in done:
                    continue
                warm = None
                if source is not None:
                    earlier = run_ours("bohb", source, seed + 1000, settings)
                    warm = from_results([(name, [(c, b, s, v) for c, b, s, v, _ in earlier])], target.space,
                                        ladder, say=lambda s: None)
                evals = run_ours("bohb", target, seed, settings, warm_start=warm)
                tr = trace(evals, target)
                hit = reach(tr, args.target)
                r = {"source": name, "seed": seed, "final": tr[-1][1], "first_bracket": tr[12][1],
                     "evals_to_target": hit[0] if hit else None, "cost_to_target": hit[1] if hit else None,
                     "evals": len(tr), "cost": tr[-1][0]}
                done[(name, seed)] = r
                fh.write(json.dumps(r) + "\n")
                fh.flush()
        from scipy.stats import wilcoxon
    print(f"target Fetch Shelf (tabular), BOHB, {args.seeds} seeds, {args.iterations} iterations; "
          f"regret target {args.target:g}")
    print(f"{'start':<11} {'evals to target':>16} {'planner-s to target':>20} {'misses':>7} "
          f"{'regret @13':>11} {'final regret':>13} {'p (evals)':>10} {'p (@13)':>8}")
    rows = {name: [done[(name, s)] for s in range(args.seeds)] for name in ["cold", *sources]}

    def to_target(rs, key, full):
        return np.array([r[key] if r[key] is not None else r[full] for r in rs], dtype=float)

    base_e = to_target(rows["cold"], "evals_to_target", "evals")
    base_13 = np.array([r["first_bracket"] for r in rows["cold"]])
    for name, rs in rows.items():
        e = to_target(rs, "evals_to_target", "evals")
        c = to_target(rs, "cost_to_target", "cost")
        misses = sum(r["evals_to_target"] is None for r in rs)
        r13 = np.array([r["first_bracket"] for r in rs])
        fin = np.array([r["final"] for r in rs])
        p1 = "" if name == "cold" else f"{wilcoxon(e, base_e, zero_method='zsplit').pvalue:10.3g}"
        p2 = "" if name == "cold" else f"{wilcoxon(r13, base_13, zero_method='zsplit').pvalue:8.3g}"
        print(f"{name:<11} {np.mean(e):8.1f} (med {np.median(e):4.0f}) {np.mean(c):11.1f} (med {np.median(c):5.0f}) "
              f"{misses:7d} {np.mean(r13):11.3f} {np.mean(fin):13.3f} {p1:>10} {p2:>8}")
    print("(evals/planner-s to target: mean (median); a miss counts the whole run)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
