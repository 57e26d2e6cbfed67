"""Wall time beyond planning for evaluations at a 1 s budget on the local worker pool.

    python benchmarks/overhead.py [--jobs 12] [--workers 2] [--budget 1.0] [--engine auto]

Runs the same jobs (the quickstart's problems, default RRTConnect) through
persistent workers and compares, in this one process, the wall time of the
whole batch with the ideal: total planning time / workers (planning time is
what the workers report spending in the planner). The ratio minus one is the
overhead: process start-up, loading problems, messages, scoring. Target:
under 10 %.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = [str(ROOT / "scenes" / "problems" / f) for f in
            ("fetch_box.yaml", "fetch_box_turned.yaml", "fetch_table.yaml")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=12)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--budget", type=float, default=1.0)
    parser.add_argument("--engine", default="auto")
    args = parser.parse_args()

    from hyperplan.executors.local import LocalExecutor
    from hyperplan.planning.job import PlanningJob

    pool = LocalExecutor(args.workers, args.engine)
    try:
        t0 = time.monotonic()
        futures = [pool.submit(PlanningJob(problems=PROBLEMS, planner="RRTConnect", budget=args.budget,
                                   engine=args.engine, id=f"j{i}")) for i in range(args.jobs)]
        outcomes = [f.result() for f in cf.as_completed(futures)]
        wall = time.monotonic() - t0
    finally:
        pool.close()
    planning = sum(o.timings.get("plan", 0.0) for o in outcomes)
    loading = sum(o.timings.get("load", 0.0) for o in outcomes)
    ideal = planning / args.workers
    print(f"{args.jobs} jobs x {len(PROBLEMS)} problems x {args.budget:g} s on {args.workers} workers "
          f"({outcomes[0].worker.split(':')[0]}..., engine {args.engine})")
    print(f"wall {wall:.2f} s; planning {planning:.2f} s in all (ideal wall {ideal:.2f} s); "
          f"loading problems {loading:.2f} s in all")
    print(f"wall / ideal = {wall / ideal:.3f}  ->  overhead {100 * (wall / ideal - 1):.1f} % "
          f"(includes starting {args.workers} worker processes once)")


if __name__ == "__main__":
    main()
