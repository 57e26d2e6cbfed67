"""What seeding every run costs: a fresh planner per run against one planner reused for all runs.

    python benchmarks/seeding.py [--engine native] [--runs 30] [--planner RRTConnect]

Seeded runs reseed OMPL and build the planner anew before each run
(:mod:`hyperplan.planning.seeding`); before, one planner was set up per problem and
cleared between runs. This plans ``--runs`` single runs on the Fetch box
problem both ways, in this one process, and prints the mean time per run
(planner setup + solve) and the ratio seeded / reused.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", default="native", choices=["native", "python"])
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--planner", default="RRTConnect")
    args = parser.parse_args()

    from hyperplan.engines import get_engine
    from hyperplan.planning.job import PlanningJob as Job
    engine = get_engine(args.engine)
    job = Job(problems=[BOX], planner=args.planner, budget=10.0, max_runs=1)
    spec = engine.registry().get(job.planner)
    params = spec.parse_params({})
    prep = engine.prepare(BOX)

    def timed(call) -> list[float]:
        """Wall seconds of ``call(i)`` for each of the runs."""
        out = []
        for i in range(args.runs):
            t0 = time.perf_counter()
            call(i)
            out.append(time.perf_counter() - t0)
        return out

    def reused() -> list[float]:
        if args.engine == "native":
            planning = engine._planning(prep, job, spec, params)
            return timed(lambda _: planning.run(10.0, False, 1.0, False))
        ss, _p, counter, _k = engine._setup(prep, job, spec, params)
        return timed(lambda _: engine._one_run(ss, ss.getProblemDefinition(), prep, job, 0, 10.0, counter,
                                               anytime=False))

    def seeded() -> list[float]:
        return timed(lambda i: list(engine._run_problem(prep, Job(**{**job.to_dict(), "seed": i}), spec, params)))

    def setup_only() -> list[float]:
        setup = engine._planning if args.engine == "native" else engine._setup
        return timed(lambda _: setup(prep, job, spec, params))

    a, b, c = reused(), seeded(), setup_only()
    print(f"{args.engine} engine, {args.planner} on fetch_box, {args.runs} single runs each")
    print(f"  reused planner: mean {statistics.mean(a) * 1e3:.1f} ms per run")
    print(f"  seeded (fresh planner per run): mean {statistics.mean(b) * 1e3:.1f} ms per run")
    print(f"  planner setup alone: mean {statistics.mean(c) * 1e3:.2f} ms "
          f"({statistics.mean(c) / statistics.mean(a):.3f} of a reused run)")
    print(f"  seeded / reused = {statistics.mean(b) / statistics.mean(a):.2f}")


if __name__ == "__main__":
    main()
