"""Default RRTConnect on MotionBenchMaker's Fetch problems: the robot as spheres against the robot as meshes.

    python benchmarks/planning_spheres.py MBM_DIR [--every 5] [--time 10] [--seed 0] [--fine | --shipped]

MBM_DIR holds the sets imported by ``hyperplan problems import-mbm --robot
fetch --output MBM_DIR`` (one folder per set). Every ``--every``-th problem of
each set is planned once with each collision model, both in this one process
(native engine), alternating per problem so that machine load hits both
alike. Prints per set and overall: solved counts, the median solve time
(unsolved runs count as the time limit) and the ratio mesh / spheres. With
``--fine`` the two sides are the sphere model without its fine covering
(``coarse``) and with it (``spheres``), instead of meshes and spheres. With
``--shipped`` a third side, ``shipped``, plans on the spherized URDF the
model cache holds (VAMP's own sphere model) without confirmation: VAMP's kind
of model, which is not conservative (paths found on it may touch the meshes),
to show how much of VAMP's speed the model alone would bring here.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from mbm_sets import add_arguments, problem_sets, solve_time  # noqa: E402


def median_time(records, limit: float) -> float:
    return float(np.median([solve_time(r, limit) for r in records])) if records else math.nan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(parser, every=5)
    parser.add_argument("--fine", action="store_true",
                        help="compare the sphere model without its fine covering with it (not meshes with spheres)")
    parser.add_argument("--shipped", action="store_true",
                        help="also plan on the shipped spherized URDF, unconfirmed (not conservative)")
    args = parser.parse_args()
    if args.fine and args.shipped:
        parser.error("--fine and --shipped: choose one")

    from hyperplan.engines.native import NativeEngine
    from hyperplan.engines.native.spheres import sphere_arrays
    from hyperplan.planning.job import PlanningJob
    from hyperplan.robot.spheres import robot_spheres

    class WithoutFine(NativeEngine):
        """The sphere model without its fine covering (read from the sphere cache for each job)."""

        def spheres(self, desc, other_joints=None):
            return sphere_arrays(desc, robot_spheres(desc, fine=False), other_joints)

    class Shipped(NativeEngine):
        """The shipped spherized URDF alone: a sphere hit is a collision, no mesh confirms it."""

        def spheres(self, desc, other_joints=None):
            return sphere_arrays(desc, robot_spheres(desc, source="shipped"), other_joints, confirm=False)

    engine = NativeEngine()
    # side: (engine, collision model)
    sides = ({"coarse": (WithoutFine(), "spheres"), "spheres": (engine, "spheres")} if args.fine
             else {"mesh": (engine, "mesh"), "spheres": (engine, "spheres")})
    if args.shipped:
        sides["shipped"] = (Shipped(), "spheres")
    models = tuple(sides)
    overall = {m: [] for m in models}

    def ratios(records: dict) -> str:
        """the first side's median over each other side's ("ratio" alone where there are two sides)"""
        first = median_time(records[models[0]], args.time)
        if len(models) == 2:
            return f"ratio {first / median_time(records[models[1]], args.time):.1f}x"
        return "ratio " + ", ".join(f"{m} {first / median_time(records[m], args.time):.1f}x" for m in models[1:])
    t_start = time.time()
    for name, files in problem_sets(args):
        per = {m: [] for m in models}
        for k, path in enumerate(files):
            order = models if k % 2 == 0 else models[::-1]
            for m in order:
                side, collision = sides[m]
                job = PlanningJob(problems=[str(path)], planner="RRTConnect", budget=args.time, max_runs=1,
                                  collision=collision, seed=args.seed)
                rec = next(iter(side.run(job)))
                per[m].append(rec)
        line = [f"{name:17s} {len(files):3d} problems"]
        for m in models:
            solved = sum(r.status == "exact" for r in per[m])
            bad = sum(r.status in ("invalid_start", "invalid_goal") for r in per[m])
            line.append(f"{m}: solved {solved}, median {median_time(per[m], args.time) * 1e3:8.1f} ms"
                        + (f" ({bad} invalid start/goal)" if bad else ""))
            overall[m] += per[m]
        print("; ".join(line) + "; " + ratios(per), flush=True)
    line = [f"{'all':17s} {len(overall[models[0]]):3d} problems"]
    for m in models:
        solved = sum(r.status == "exact" for r in overall[m])
        line.append(f"{m}: solved {solved}, median {median_time(overall[m], args.time) * 1e3:8.1f} ms")
    print("; ".join(line) + "; " + ratios(overall) + f" (wall {time.time() - t_start:.0f} s)")


if __name__ == "__main__":
    main()
