"""How far the tabular benchmark's small budgets rank configurations as the largest one does.

    python benchmarks/tabular_ranks.py [--tables fetch-shelf fetch-box baxter-box] [--top 8]

From the recorded table alone (no optimizer): for each budget of the
Hyperband schedule (B/9, B/3, B), the Spearman correlation of every
configuration's noise-free (expected) loss with its loss at B, which planners make up
the best 15 % at that budget, and where the best configurations at B rank
at the smaller budgets; and how many configurations score far lower in
their recorded order (one draw) than in expectation. docs/optimizers.md quotes it.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np
from scipy.stats import spearmanr

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from optsuite.tabular import Tabular  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tables", nargs="*", default=["fetch-shelf", "fetch-box", "baxter-box"])
    ap.add_argument("--top", type=int, default=8, help="best configurations at B to follow down the budgets")
    args = ap.parse_args(argv)
    for table in args.tables:
        tab = Tabular(table)
        big = tab.max_budget
        budgets = [big / tab.eta ** 2, big / tab.eta, big]
        losses = {b: tab.expected_losses(b) for b in budgets}
        planners = np.array([c["planner"] for c in tab.configs])
        n_top = int(round(0.15 * len(tab.configs)))
        print(f"{table}: {len(tab.configs)} configurations, optimum {tab.optimum:.3f}")
        recorded = np.array([tab.loss_at(i, big) for i in range(len(tab.configs))])
        lucky = np.flatnonzero(losses[big] - recorded > 0.5)
        if lucky.size:
            worst = lucky[np.argmax(losses[big][lucky] - recorded[lucky])]
            print(f"  {lucky.size} configurations score > 0.5 s lower in recorded order than in expectation; "
                  f"most: #{worst} {tab.configs[worst]['planner']} {recorded[worst]:.3f} recorded, "
                  f"{losses[big][worst]:.3f} expected")
        for b in budgets:
            rho = spearmanr(losses[b], losses[big]).correlation
            top = Counter(planners[np.argsort(losses[b], kind="stable")[:n_top]]).most_common(5)
            print(f"  b = {b:.3f} s: Spearman vs B {rho:.2f}; best {n_top}: "
                  + ", ".join(f"{p} {k}" for p, k in top)
                  + f"; 15 % quantile {np.quantile(losses[b], 0.15):.2f}, median {np.median(losses[b]):.2f}")
        for i in np.argsort(losses[big], kind="stable")[:args.top]:
            ranks = [int((losses[b] < losses[b][i]).sum()) for b in budgets[:-1]]
            print(f"  #{i:<3d} {tab.configs[i]['planner']:<11s} loss at B {losses[big][i]:.3f}; rank at "
                  + ", ".join(f"{b:.3f} s: {r} (loss {losses[b][i]:.2f})" for b, r in zip(budgets, ranks)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
