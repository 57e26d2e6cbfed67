"""How often collision: vamp's lazy self check plans again, and what that costs.

    python benchmarks/vamp_replans.py MBM_DIR [--every 5] [--time 10] [--seed 0] [--sets box,cage]
                                      [--planner RRTConnect]

One run per problem (seeded as the engine seeds run 0 of a job), the planner at
OMPL's defaults, collision: vamp at its defaults (padding, the lazy self check).
The engine's records do not carry how often a run threw its path away, so this
calls the native ``Planning.run`` the engine would, and reads its ``replans``.
Prints, per set and over all, how many runs handed over their first path and
how many planned again, with the median solve time of each group (an unsolved
run counts as ``--time``).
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
    add_arguments(parser, every=5)
    parser.add_argument("--planner", default="RRTConnect")
    args = parser.parse_args()

    from hyperplan.engines.native import NativeEngine, _native
    from hyperplan.engines.vamp import VampOptions
    from hyperplan.planning.job import PlanningJob
    from hyperplan.planning.seeding import run_seed

    engine = NativeEngine()
    spec = engine.registry().get(args.planner)
    groups: dict[str, dict[bool, list[float]]] = {}
    for name, files in problem_sets(args):
        groups[name] = {False: [], True: []}
        for path in files:
            job = PlanningJob(problems=[str(path)], planner=args.planner, budget=args.time, max_runs=1,
                              collision="vamp", seed=args.seed)
            prep = engine.prepare(str(path), collision="vamp", vamp=VampOptions.of(job))
            _native.set_seed(run_seed(job.seed, job.id, prep.problem.id, 0))
            r = engine._planning(prep, job, spec, spec.parse_params({})).run(args.time)
            t = r["time"] if r["status"] == "exact" else args.time
            groups[name][r["replans"] > 0].append(t)
        print(line(name, groups[name]), flush=True)
    print(line("all", {k: [t for g in groups.values() for t in g[k]] for k in (False, True)}))


def line(name: str, g: dict[bool, list[float]]) -> str:
    def part(times: list[float]) -> str:
        return f"{len(times):3d} (median {statistics.median(times) * 1e3:8.1f} ms)" if times else "  0"
    return f"{name:17s} first path kept {part(g[False])}; planned again {part(g[True])}"


if __name__ == "__main__":
    main()
