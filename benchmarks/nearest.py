"""Tree planners' nearest neighbours: the native engine's k-d tree against OMPL's GNAT, on MotionBenchMaker's Fetch problems.

    python benchmarks/nearest.py MBM_DIR [--planner RRTConnect] [--every 10] [--time 10] [--collision spheres] [--sets box,cage]

MBM_DIR holds the sets ``hyperplan problems import-mbm --robot fetch --output
MBM_DIR`` wrote. Every ``--every``-th problem of each set is planned once
with each tree in this one process, alternating which goes first. The seed
is the same, and so are the plans: both trees are exact and take the same
seed from OMPL's seed sequence, so the runs are paired (for a planner that
stops at its first solution the script checks that solved runs made the
same number of collision checks; an optimizing one uses all its time, and
does more in it with the faster tree).
Prints per set and overall: the median solve time with each tree
(unsolved runs count as the time limit), the median of the per-problem
ratios GNAT / k-d, the ratio of the summed times, and the ratio of the
summed check counts k-d / GNAT (for a planner that uses all its time, such
as RRTstar, the time ratios are 1 and this is the one that says how much
more the planner did with the k-d tree).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from mbm_sets import add_arguments, problem_sets, solve_time  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(parser, every=10)
    parser.add_argument("--planner", default="RRTConnect")
    parser.add_argument("--collision", default="spheres", choices=("mesh", "spheres"))
    args = parser.parse_args()

    from hyperplan.engines.native import NativeEngine, _native
    from hyperplan.planning.job import PlanningJob

    engine = NativeEngine()
    trees = ("gnat", "kd")
    everything = {t: [] for t in trees}  # records
    unpaired = 0
    t_start = time.time()

    def summary(name: str, records: dict) -> str:
        g, k = (np.array([solve_time(r, args.time) for r in records[t]]) for t in trees)
        cg, ck = (sum(r.checks for r in records[t]) for t in trees)
        return (f"{name:17s} {len(g):3d} problems; median gnat {np.median(g) * 1e3:8.1f} ms, kd {np.median(k) * 1e3:8.1f} ms;"
                f" per-problem ratio gnat/kd median {np.median(g / k):.2f}x; summed {g.sum() / k.sum():.2f}x;"
                f" checks kd/gnat {ck / max(cg, 1):.2f}x")

    for name, files in problem_sets(args):
        per = {t: [] for t in trees}
        for i, path in enumerate(files):
            recs = {}
            for t in trees if i % 2 == 0 else trees[::-1]:
                _native.use_kd_trees(t == "kd")
                job = PlanningJob(problems=[str(path)], planner=args.planner, budget=args.time, max_runs=1,
                                  collision=args.collision, seed=args.seed)
                recs[t] = next(iter(engine.run(job)))
            _native.use_kd_trees(True)
            if recs["gnat"].status == recs["kd"].status == "exact" and recs["gnat"].checks != recs["kd"].checks:
                unpaired += 1
            for t in trees:
                per[t].append(recs[t])
                everything[t].append(recs[t])
        print(summary(name, per), flush=True)
    print(summary("all", everything) + f" (wall {time.time() - t_start:.0f} s)")
    print(f"solved runs whose check counts differ between the trees: {unpaired}")


if __name__ == "__main__":
    main()
