"""How many reported solutions collide between the planner's motion checks? Re-validation at 2x, 5x, 10x.

    python benchmarks/path_validation.py [--problems 2] [--runs 10] [--time 2]
        [--planners RRTConnect,BKPIECE1,KPIECE1,RRT] [--segment-fractions 0.005]
        [--checker fcl|native] [--robots fetch,baxter]

Plans with the native engine (one worker process) on the first ``--problems``
instances of every shipped class for each robot (``scenes/generated/``),
``--runs`` runs per planner and problem (speed mode, simplification on, so
each run gives a raw and a simplified path), at each ``--segment-fractions``
value. Every path is then re-checked in this process at 1x (the planner's own
resolution: must find nothing with the planner's checker), 2x, 5x and 10x
finer, and the table gives the fraction of paths with a state in collision.
``--checker fcl`` (default) is python-fcl, independent of the planner's
checker; ``native`` is the planner's own, 16x faster (then the 1x column is a
self-test: it must be 0). Without the native engine built, it plans with the
Python engine (and ``--checker fcl`` is then the planner's own checker).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from hyperplan.executors.process import WorkerProcess  # noqa: E402
from hyperplan.planning.job import PlanningJob  # noqa: E402
from hyperplan.problems.problem import load_problem  # noqa: E402
from hyperplan.planning.validation import PathValidator  # noqa: E402

CLASSES = ("box", "shelf", "table", "tall", "narrow")
FACTORS = (1, 2, 5, 10)


def engine_name() -> str:
    import subprocess
    ok = subprocess.run([sys.executable, "-c", "import hyperplan.engines.native.engine"],
                        capture_output=True).returncode == 0
    return "native" if ok else "python"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=2, help="instances per class and robot")
    ap.add_argument("--runs", type=int, default=10, help="runs per planner and problem")
    ap.add_argument("--time", type=float, default=2.0, help="budget per job (s); runs stop when it is used")
    ap.add_argument("--planners", default="RRTConnect,BKPIECE1,KPIECE1,RRT")
    ap.add_argument("--segment-fractions", default="0.005")
    ap.add_argument("--checker", default="fcl", choices=["fcl", "native"])
    ap.add_argument("--robots", default="fetch,baxter")
    args = ap.parse_args()
    engine = engine_name()
    fractions = [float(v) for v in args.segment_fractions.split(",")]
    planners = args.planners.split(",")
    problems = []
    for robot in args.robots.split(","):
        for cls in CLASSES:
            files = sorted((ROOT / "scenes" / "generated" / robot / cls).glob("problem*.yaml"))[: args.problems]
            problems += [(robot, cls, str(f)) for f in files]
    print(f"engine {engine}, checker {args.checker}, {len(problems)} problems, planners {', '.join(planners)}, "
          f"up to {args.runs} runs of at most {args.time:g} s per job", flush=True)
    worker = WorkerProcess(engine=engine)
    # counts[(fraction, kind, factor)] = [failed, total]; per class too
    counts: dict[tuple, list[int]] = defaultdict(lambda: [0, 0])
    examples: list[str] = []
    contacts: dict[tuple, Counter] = defaultdict(Counter)  # (fraction, kind) -> colliding pairs at 10x
    started = time.monotonic()
    try:
        for fraction in fractions:
            validators = {f: PathValidator(args.checker, f, fraction) for f in FACTORS}
            for robot, cls, file in problems:
                pid = load_problem(file).id
                for planner in planners:
                    job = PlanningJob(problems=[file], planner=planner, budget=args.time, max_runs=args.runs,
                              simplify=True, simplify_time=0.5, segment_fraction=fraction,
                              paths=True)
                    out = worker.run(job)
                    for _key, kept in sorted(out.paths.items()):
                        for kind, states in kept.items():
                            for factor, v in validators.items():
                                verdict = v.check(file, np.array(states), path=kind)
                                for key in ((fraction, kind, factor), (fraction, kind, factor, robot, cls)):
                                    counts[key][1] += 1
                                    counts[key][0] += not verdict.valid
                                if not verdict.valid and factor == 10:
                                    contacts[(fraction, kind)][f"{robot}: {verdict.contact}"] += 1
                                    if len(examples) < 8:
                                        examples.append(verdict.describe(planner, pid))
                print(f"  [{time.monotonic() - started:5.0f}s] fraction {fraction:g} {pid}: "
                      f"{counts[(fraction, 'raw', 10)][1]} raw paths so far", flush=True)
    finally:
        worker.close()

    print()
    print("| segment_fraction | path | paths | fail at 1x | 2x | 5x | 10x |")
    print("|---|---|---|---|---|---|---|")
    for fraction in fractions:
        for kind in ("raw", "simplified"):
            n = counts[(fraction, kind, 1)][1]
            cells = [f"{100 * counts[(fraction, kind, f)][0] / max(n, 1):.1f} %" for f in FACTORS]
            print(f"| {fraction:g} | {kind} | {n} | " + " | ".join(cells) + " |")
    print()
    print("per robot and class, 10x finer (raw / simplified failing):")
    for fraction in fractions:
        for robot in args.robots.split(","):
            row = []
            for cls in CLASSES:
                r = counts[(fraction, "raw", 10, robot, cls)]
                s = counts[(fraction, "simplified", 10, robot, cls)]
                row.append(f"{cls} {r[0]}/{r[1]} / {s[0]}/{s[1]}")
            print(f"  {fraction:g} {robot}: " + ", ".join(row))
    print()
    print("colliding pairs at 10x finer (most frequent):")
    for (fraction, kind), tally in sorted(contacts.items()):
        top = ", ".join(f"{pair} ({n})" for pair, n in tally.most_common(8))
        print(f"  {fraction:g} {kind}: {top}")
    if examples:
        print()
        print("examples:")
        for e in examples:
            print("  " + e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
