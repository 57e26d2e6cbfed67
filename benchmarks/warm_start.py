"""Warm start against cold start on the tabular benchmark (Fetch Shelf, the quickstart's problems).

For each seed: an earlier BOHB run (seed + 1000, the full schedule) on a
source table, then two BOHB runs on the target table with the same seed,
one cold and one warm-started from the earlier run's results
(:func:`hyperplan.optimizers.warm_start.from_results`, the same code that
reads a store). Sources:

* ``fetch-box``: the same robot, the Box class (the paper's curriculum: Box before Shelf);
* ``baxter-box``: another robot;
* ``unrelated``: the Shelf table with its records shuffled among the
  configurations (losses that say nothing about the configurations), one
  fixed shuffle for every seed: one unrelated source, met 50 or 250 times
  (``--shuffle N`` takes another one, row ``unrelated-N``);
* ``unrelated-new``: a new shuffle for every seed (shuffle ``10000 + seed``):
  unrelated sources as they come, which is what "an unrelated run" means
  for a user;
* ``cold-reseeded``: not a warm start, the noise floor: a cold run whose
  optimizer seed is ``seed + 10000`` (the problem's noise stream is the same).
  A warm start that changes nothing but the optimizer's random stream would
  differ from cold this much.

Reported: evaluations and planner-seconds until the incumbent's regret is
at most ``--target`` (runs that never get there count their whole length
and are counted as misses), the regret after the first bracket (13
evaluations with the tables' budgets), and the final regret; paired Wilcoxon warm vs cold.

Run: ``nice -n 10 python benchmarks/warm_start.py --seeds 250`` (about 8 minutes on 2 cores as two processes, ``--shard 0/2`` and ``--shard 1/2``, then ``--report``)
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from hyperplan.optimizers.hyperband import hyperband_schedule  # noqa: E402
from hyperplan.optimizers.warm_start import WARM_FIRST, from_results  # noqa: E402
from optsuite.drivers import code_digest, confirm_of, parse_spec, run_ours, trace  # noqa: E402
from optsuite.tabular import Tabular, data_digest  # noqa: E402


def reach(tr, target):
    """(evaluations, cost) until the regret is <= target; None when never."""
    for k, (cost, regret) in enumerate(tr):
        if regret <= target:
            return k + 1, cost
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first-seed", type=int, default=0, help="seeds first..first+seeds-1")
    ap.add_argument("--iterations", type=int, default=12)
    ap.add_argument("--targets", type=float, nargs="*", default=[1.4, 0.5],
                    help="regrets to reach, seconds of L_q (default 1.4 0.5)")
    ap.add_argument("--cache", type=Path, default=None,
                    help="default: benchmarks/.cache/warm_start@<digest of the recorded table>-<of the code>.jsonl")
    ap.add_argument("--shard", type=lambda t: tuple(map(int, t.split("/"))), default=(0, 1),
                    help="K/N: compute only the seeds s with s %% N == K (to run N processes)")
    ap.add_argument("--report", action="store_true", help="only print the table from the cache")
    ap.add_argument("--shuffle", type=int, default=1,
                    help="the fixed shuffle of the 'unrelated' source (row 'unrelated-N' unless 1)")
    ap.add_argument("--first", type=int, default=WARM_FIRST,
                    help=f"best configurations of the earlier run tried first (optimizer.warm_start_first; "
                         f"default {WARM_FIRST}, 0: they only feed the model)")
    ap.add_argument("--bohb", default="", help="BOHB settings of the target runs, e.g. 'random_fraction=0.5'")
    args = ap.parse_args(argv)
    _, kwargs = parse_spec(f"bohb[{args.bohb}]")
    if args.cache is None:
        tag = f"[{args.bohb}]" if args.bohb else ""
        tag += f"[first={args.first}]" if args.first != WARM_FIRST else ""
        args.cache = ROOT / "benchmarks" / ".cache" / f"warm_start{tag}@{data_digest()}-{code_digest()}.jsonl"
    target = Tabular("fetch-shelf")
    unrelated = "unrelated" if args.shuffle == 1 else f"unrelated-{args.shuffle}"
    fixed = {"fetch-box": Tabular("fetch-box"), "baxter-box": Tabular("baxter-box"),
             unrelated: Tabular("fetch-shelf", shuffle_seed=args.shuffle)}
    # source tables by seed (None: a cold run)
    sources = {**{name: (lambda seed, t=t: t) for name, t in fixed.items()},
               "unrelated-new": lambda seed: Tabular("fetch-shelf", shuffle_seed=10_000 + seed),
               "cold-reseeded": None}
    settings = {"min_budget": target.min_budget, "max_budget": target.max_budget, "eta": 3,
                "iterations": args.iterations}
    first_bracket = hyperband_schedule(target.min_budget, target.max_budget, 3, 1)[0]
    ladder = sorted(first_bracket.budgets)
    n_first = sum(first_bracket.n)      # 13 evaluations with the tables' budgets (1/6 .. 1.5 s)
    done = {}
    if args.cache.exists():
        for line in args.cache.read_text().splitlines():
            r = json.loads(line)
            done[(r["source"], r["seed"])] = r
    args.cache.parent.mkdir(parents=True, exist_ok=True)
    with open(args.cache, "a") as fh:
        if args.report:
            args.shard = (args.seeds, 1)        # nothing to compute
        for seed in range(args.first_seed + args.shard[0], args.first_seed + args.seeds, args.shard[1]):
            for name, source in [("cold", None), *sources.items()]:
                if (name, seed) in done:
                    continue
                warm = None
                if source is not None:
                    earlier = run_ours("bohb", source(seed), seed + 1000, settings)
                    warm = from_results([(name, [(c, b, s, v) for c, b, s, v, _ in earlier])], target.space,
                                        ladder, first=args.first, say=lambda s: None)
                opt_seed = seed + 10_000 if name == "cold-reseeded" else seed
                evals = run_ours("bohb", target, opt_seed, settings, kwargs, warm_start=warm, noise_seed=seed)
                tr = trace(evals, target, confirm_of("bohb", kwargs))
                r = {"source": name, "seed": seed, "final": tr[-1][1], "first_bracket": tr[min(n_first, len(tr)) - 1][1],
                     "trace": tr, "evals": len(tr), "cost": tr[-1][0]}
                done[(name, seed)] = r
                fh.write(json.dumps(r) + "\n")
                fh.flush()
        from scipy.stats import wilcoxon
    seeds = [s for s in range(args.first_seed, args.first_seed + args.seeds)
             if all((name, s) in done for name in ["cold", *sources])]
    if len(seeds) < args.seeds:
        print(f"only {len(seeds)} of {args.seeds} seeds are complete")
    print(f"target Fetch Shelf (tabular), BOHB, {len(seeds)} seeds, {args.iterations} iterations")
    rows = {name: [done[(name, s)] for s in seeds] for name in ["cold", *sources]}
    base_13 = np.array([r["first_bracket"] for r in rows["cold"]])
    base_fin = np.array([r["final"] for r in rows["cold"]])
    for target_regret in args.targets:
        print(f"\nregret target {target_regret:g}")
        print(f"{'start':<13} {'evals to target':>16} {'planner-s to target':>20} {'misses':>7} "
              f"{f'regret @{n_first}':>11} {'final regret':>13} {'p (evals)':>10} {f'p (@{n_first})':>8} {'p (final)':>9}")
        hits = {name: [reach(r["trace"], target_regret) for r in rs] for name, rs in rows.items()}
        base_e = np.array([h[0] if h else r["evals"] for h, r in zip(hits["cold"], rows["cold"])], dtype=float)
        for name, rs in rows.items():
            e = np.array([h[0] if h else r["evals"] for h, r in zip(hits[name], rs)], dtype=float)
            c = np.array([h[1] if h else r["cost"] for h, r in zip(hits[name], rs)], dtype=float)
            misses = sum(h is None for h in hits[name])
            r13 = np.array([r["first_bracket"] for r in rs])
            fin = np.array([r["final"] for r in rs])
            p1 = "" if name == "cold" else f"{wilcoxon(e, base_e, zero_method='zsplit').pvalue:10.3g}"
            p2 = "" if name == "cold" else f"{wilcoxon(r13, base_13, zero_method='zsplit').pvalue:8.3g}"
            p3 = "" if name == "cold" else f"{wilcoxon(fin, base_fin, zero_method='zsplit').pvalue:9.3g}"
            print(f"{name:<13} {np.mean(e):8.1f} (med {np.median(e):4.0f}) {np.mean(c):11.1f} (med {np.median(c):5.0f}) "
                  f"{misses:7d} {np.mean(r13):11.3f} {np.mean(fin):13.3f} {p1:>10} {p2:>8} {p3:>9}")
    print("(evals/planner-s to target: mean (median); a miss counts the whole run)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
