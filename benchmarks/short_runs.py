"""Short runs: does BOHB's model take part in the quickstart's 40 evaluations?

The quickstart runs 6 Hyperband iterations over 3 budgets (40 evaluations,
of which 28 are new configurations). This script runs BOHB variants on the
tabular benchmark's tables (the Fetch Shelf table is the quickstart's three
problems) with that schedule and prints, over ``--seeds`` seeds, how many
new configurations the model proposed, when it proposed its first one, and
the final regret (mean, s.e.), next to Hyperband's, with a paired Wilcoxon
test of each BOHB variant against Hyperband with the same confirmation
(the only difference left is the model).

Run: ``nice -n 10 python benchmarks/short_runs.py --seeds 50``
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from hyperplan.optimizers import BOHB, Hyperband  # noqa: E402
from hyperplan.optimizers.base import DEFAULT_CONFIRM  # noqa: E402
from optsuite.drivers import HPBANDSTER_LIKE, trace  # noqa: E402
from optsuite.tabular import Tabular  # noqa: E402

# name: (optimizer, its settings)
VARIANTS = {"bohb (as HpBandSter)": (BOHB, HPBANDSTER_LIKE), "bohb": (BOHB, {}),
            "bohb, confirm 1": (BOHB, {"confirm": 1}), "bohb, pooled budgets": (BOHB, {"pool_budgets": True}),
            "hyperband": (Hyperband, {}), "hyperband, confirm 1": (Hyperband, {"confirm": 1})}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first-seed", type=int, default=0, help="seeds first..first+seeds-1")
    ap.add_argument("--iterations", type=int, default=6)
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS), choices=list(VARIANTS), metavar="NAME",
                    help=f"default: all of {list(VARIANTS)}")
    args = ap.parse_args(argv)
    from scipy.stats import wilcoxon
    print(f"{'table':<12} {'optimizer':<22} {'evals':>5} {'model picks':>11} {'first at':>8} "
          f"{'regret':>8} {'s.e.':>7} {'p vs hb':>8}")
    # Hyperband first: the BOHB rows are tested against it
    order = sorted(args.variants, key=lambda v: VARIANTS[v][0] is not Hyperband)
    for table in ("fetch-shelf", "fetch-box", "baxter-box"):
        problem = Tabular(table)
        per_seed = {}
        for name in order:
            kind, kw = VARIANTS[name]
            picks, first, regrets, n = [], [], [], []
            for seed in range(args.first_seed, args.first_seed + args.seeds):
                common = dict(min_budget=problem.min_budget, max_budget=problem.max_budget, eta=3,
                              n_iterations=args.iterations, seed=seed)
                opt = kind(problem.space, **common, **kw)
                rng = np.random.default_rng([seed, 99])
                evals, model = [], []
                while not opt.finished:
                    job = opt.ask()
                    status, loss, cost = problem.evaluate(job.config, job.budget, rng)
                    opt.tell(job.id, loss, status)
                    evals.append((dict(job.config), job.budget, status, loss, cost))
                    if job.rung == 0:
                        model.append(job.model_based)
                n.append(len(evals))
                picks.append(sum(model))
                first.append(model.index(True) + 1 if any(model) else math.nan)
                regrets.append(trace(evals, problem, opt.confirm)[-1][1])
            r = np.array(regrets)
            confirm = kw.get("confirm", DEFAULT_CONFIRM)
            if kind is Hyperband:
                per_seed[confirm] = r
            base = per_seed.get(confirm)
            p = f"{wilcoxon(r, base, zero_method='zsplit').pvalue:8.2g}" \
                if kind is not Hyperband and base is not None and np.any(r != base) else f"{'':>8}"
            first_at = f"{np.nanmean(first):8.1f}" if not np.all(np.isnan(first)) else f"{'-':>8}"
            print(f"{table:<12} {name:<22} {np.mean(n):5.1f} {np.mean(picks):11.1f} {first_at} "
                  f"{r.mean():8.3f} {r.std(ddof=1) / math.sqrt(r.size):7.3f} {p}", flush=True)
    print("(model picks: new configurations the model proposed; first at: which new configuration was "
          "the model's first; p vs hb: paired Wilcoxon against hyperband with the same confirm)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
