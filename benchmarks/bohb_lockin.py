"""Why BOHB locked in: what its model does on the suite's synthetic problems.

For each BOHB variant and problem, over ``--seeds`` instances, prints:

* ``locked``: share of runs whose final incumbent is not on the best planner;
* ``one-planner fits``: share of model fits whose good points all share one
  planner, and the planner's bandwidth in the good KDE then (``bw``);
* ``off-planner picks``: share of model-based picks on a planner that no
  good point has;
* ``extra dims``: mean (active dimensions of a model-based pick) minus (mean
  active dimensions of the good points): > 0 means the density ratio
  prefers candidates with more active dimensions;
* ``cat collapsed``: share of model fits in which a bool/categorical
  parameter (not the planner) has one value in all good points where it is
  active, and ``cat bw``, that parameter's bandwidth then;
* ``repeats``: share of model-based picks within 0.01 (unit scale, same
  categories) of a configuration already evaluated: the model re-proposing
  what it has;
* ``regret``: mean final regret.

Run: ``nice -n 10 python benchmarks/bohb_lockin.py --seeds 20``
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from hyperplan.optimizers import BOHB  # noqa: E402
from optsuite.drivers import HPBANDSTER_LIKE, drive, trace  # noqa: E402
from optsuite.problems import make_synthetic  # noqa: E402

VARIANTS = {
    "old (as HpBandSter)": HPBANDSTER_LIKE,
    "+ all-dims ratio": {**HPBANDSTER_LIKE, "ratio_dims": "all"},
    "+ category floor": {**HPBANDSTER_LIKE, "ratio_dims": "all", "category_floor": True},
    "+ min_bandwidth 0.03": {},
}


class Probe(BOHB):
    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.fits = []      # (one planner?, planner bandwidth)
        self.picks = []     # (off planner?, extra dims, repeat?)
        self.cats = []      # (collapsed?, bandwidth)

    def _sample(self, budget):
        config, model_based = super()._sample(budget)
        if model_based and self.model_budget() is not None:
            good, _ = self._split(self.model_budget())
            planners = set(good[:, 0].astype(int))
            kde = self._last_good
            self.fits.append((len(planners) == 1, float(kde.bandwidth[0])))
            good_dims = np.mean(np.sum(np.isfinite(good), axis=1))
            v = self.space.encode(config)
            seen = np.array([v for vs in self._vectors.values() for v in vs])
            same = np.all((np.abs(seen - v) <= 0.01) | (np.isnan(seen) & np.isnan(v)), axis=1)
            self.picks.append((int(v[0]) not in planners, np.isfinite(v).sum() - good_dims, bool(same.any())))
            for j in np.flatnonzero(self._cardinalities > 0)[1:]:
                vals = good[np.isfinite(good[:, j]), j]
                if vals.size >= 2:
                    self.cats.append((len(set(vals)) == 1, float(kde.bandwidth[j])))
        return config, model_based

    def models(self):
        m = super().models()
        self._last_good = m[0]
        return m


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--problems", nargs="*", default=["cond8", "cond8-noisy", "narrow8"])
    args = ap.parse_args(argv)
    print(f"{'problem':<10} {'variant':<22} {'locked':>7} {'1-planner fits':>15} {'bw':>7} "
          f"{'off-planner picks':>18} {'extra dims':>11} {'cat collapsed':>14} {'cat bw':>7} {'repeats':>8} "
          f"{'regret':>8}")
    for problem_name in args.problems:
        for vname, kw in VARIANTS.items():
            locked, fits, picks, regrets, cats = [], [], [], [], []
            for seed in range(args.seeds):
                problem = make_synthetic(problem_name, seed)
                # the model alone, as diagnosed before confirmation existed: the best single loss
                opt = Probe(problem.space, min_budget=1, max_budget=27, eta=3, n_iterations=12, seed=seed,
                            **{"confirm": 1, **kw})
                evals = drive(opt, problem, seed)
                regrets.append(trace(evals, problem)[-1][1])
                locked.append(opt.incumbent().job.config["planner"] != problem.planners[problem.best])
                fits += opt.fits
                picks += opt.picks
                cats += opt.cats
            fits_a, picks_a, cats_a = np.array(fits), np.array(picks), np.array(cats)
            one = fits_a[:, 0] > 0
            col = cats_a[:, 0] > 0
            print(f"{problem_name:<10} {vname:<22} {np.mean(locked):7.2f} {np.mean(one):15.2f} "
                  f"{np.mean(fits_a[one, 1]) if one.any() else float('nan'):7.3f} {np.mean(picks_a[:, 0]):18.3f} "
                  f"{np.mean(picks_a[:, 1]):11.2f} {np.mean(col):14.2f} {np.mean(cats_a[col, 1]):7.3f} "
                  f"{np.mean(picks_a[:, 2]):8.3f} {np.mean(regrets):8.4f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
