"""How much of a collision: vamp plan is VAMP's checking, and how much OMPL's loop around it.

    python benchmarks/native_ab.py build HEAD timers --timers      # once: a build whose checks time themselves
    python benchmarks/vamp_share.py timers MBM_DIR [--every 5] [--time 10] [--sets box,cage]

Default RRTConnect with ``collision: vamp``, one run per problem (seed 0),
on every ``--every``-th problem of each MotionBenchMaker set, with a native
build made ``--timers`` (benchmarks/native_ab.py: its state and motion
checks add their time to a counter). Prints per set the median share of a
solved run's time spent in VAMP's checks, and over all solved runs the
summed share and the mean cost of a check (states inside edges included).
What is left is the planner itself: sampling, nearest neighbours (our k-d
tree), motions and OMPL's bookkeeping, the same code that runs on meshes.
(``native_ab.py share`` does this for meshes against spheres.)
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from mbm_sets import add_arguments, problem_sets  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", help="a native_ab.py build made with --timers")
    add_arguments(parser, every=5)
    args = parser.parse_args()

    import native_ab

    import hyperplan.engines.native.engine as engine_module
    from hyperplan.planning.job import PlanningJob

    mod = native_ab.load(args.build)
    if not getattr(mod, "CHECK_TIMERS", False):
        sys.exit(f"{args.build}: not a --timers build (native_ab.py build REV {args.build} --timers)")
    installed = engine_module._native
    engine_module._native = mod  # the engine builds its worlds from this module
    total = checked = 0.0
    checks = solved = 0
    try:
        engine = engine_module.NativeEngine()
        for name, files in problem_sets(args):
            shares = []
            for path in files:
                job = PlanningJob(problems=[str(path)], planner="RRTConnect", budget=args.time, max_runs=1,
                                  collision="vamp", seed=args.seed)
                engine.prepare(str(path), job.representation, job.octomap_resolution, "vamp")
                before = mod.check_seconds()
                rec = list(engine.run(job))[-1]
                spent = mod.check_seconds() - before
                if rec.status != "exact":
                    continue
                shares.append(spent / rec.time)
                total += rec.time
                checked += spent
                checks += rec.checks
                solved += 1
            print(f"{name:17s} {len(files):3d} problems, {len(shares)} solved: median share in VAMP's checks "
                  f"{statistics.median(shares):.0%}" if shares else f"{name}: none solved", flush=True)
    finally:
        engine_module._native = installed
    print(f"all: {solved} solved runs, {checked:.2f} of {total:.2f} s in VAMP's checks ({checked / total:.0%}); "
          f"{checks:,} checks, {checked / checks * 1e9:.0f} ns per check")


if __name__ == "__main__":
    main()
