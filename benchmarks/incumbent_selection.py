"""How much of an optimizer's regret is the choice of its incumbent, and what confirmation does to it.

    nice -n 10 python benchmarks/incumbent_selection.py [--seeds 200] [--first-seed 1000]

On the tabular benchmark's tables (real planning, heavy-tailed noise), for
HyperPlan's three optimizers with ``confirm`` 1 (the best single loss at the
largest budget, HpBandSter's rule) and 2 (the default), over ``--seeds``
seeds at the suite's budget (12 iterations, repeats paid from it), prints:

* ``regret``: the mean regret of the incumbent (noise-free = expected loss);
* ``best seen``: the mean regret of the best configuration the run
  evaluated at the largest budget, as if an oracle had picked among them;
  ``regret - best seen`` is what the choice of the incumbent costs;
* ``>1 s``: the share of runs whose incumbent is more than 1 s worse than
  the optimum: a configuration that, in expectation, fails a problem
  now and then (t + l_max there) or returns only approximate paths;
* ``repeats``: confirmation repeats per run.

docs/optimizers.md ("The winner's curse") quotes it.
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

from optsuite.drivers import run_ours, trace  # noqa: E402
from optsuite.tabular import Tabular  # noqa: E402

TABLES = ["fetch-shelf", "fetch-box", "baxter-box"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=200)
    ap.add_argument("--first-seed", type=int, default=1000)
    ap.add_argument("--tables", nargs="*", default=TABLES)
    args = ap.parse_args(argv)
    print(f"{'table':<12} {'optimizer':<12} {'confirm':>7} {'regret':>8} {'s.e.':>7} {'best seen':>9} "
          f"{'>1 s':>6} {'repeats':>7}")
    for table in args.tables:
        problem = Tabular(table)
        settings = {"min_budget": problem.min_budget, "max_budget": problem.max_budget, "eta": 3,
                    "iterations": 12}
        for name in ("bohb", "hyperband", "random"):
            for confirm in (1, 2):
                final, seen, repeats = [], [], []
                for seed in range(args.first_seed, args.first_seed + args.seeds):
                    evals = run_ours(name, problem, seed, settings, {"confirm": confirm})
                    final.append(trace(evals, problem, confirm)[-1][1])
                    top = [problem.true_loss(c) for c, b, _, _, _ in evals if b == problem.max_budget]
                    seen.append(min(top) - problem.optimum)
                    distinct = {tuple(sorted(c.items())) for c, b, _, _, _ in evals if b == problem.max_budget}
                    repeats.append(len(top) - len(distinct))
                f = np.array(final)
                print(f"{table:<12} {name:<12} {confirm:>7} {f.mean():8.3f} {f.std(ddof=1) / math.sqrt(f.size):7.3f} "
                      f"{np.mean(seen):9.3f} {np.mean(f > 1.0):6.1%} {np.mean(repeats):7.1f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
