"""The fixed cost of one planning run, collision: vamp against meshes: a problem whose start and goal connect directly.

    python benchmarks/vamp_overhead.py [--runs 300] [--budget 2]

Fetch in the Box scene (robots/fetch.yaml, scenes/box.yaml), the goal a
0.05 rad step of the shoulder from home, the start: RRTConnect's first edge
joins them, so a run is nearly all fixed cost. In this one process (native
engine), alternating the sides, it measures per side:

* ``Planning()``: making the run's OMPL objects (SimpleSetup, the planner,
  its parameters and setup), CPU time of this thread, median of ``--runs``;
* ``run()``: the solve, as the record times it (wall) and in CPU time;
* a speed job of ``--budget`` seconds (``max_runs`` 1000, the default): how
  many runs it makes and the CPU and wall time per run, the Python side
  included (seeding, the Planning object, the record).

On a shared machine the wall times include other processes' time; the CPU
times do not.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=300, help="runs per side for the medians")
    parser.add_argument("--budget", type=float, default=2.0, help="t of the speed job (s)")
    args = parser.parse_args()

    from hyperplan.engines.native import NativeEngine, _native
    from hyperplan.planning.job import PlanningJob
    from hyperplan.robot.description import load_robot

    home = [float(v) for v in load_robot(ROOT / "robots" / "fetch.yaml").home]
    goal = list(home)
    goal[1] += 0.05
    with tempfile.TemporaryDirectory() as tmp:
        problem = Path(tmp) / "fetch_box_step.yaml"
        problem.write_text(yaml.safe_dump({"id": "fetch-box-step", "robot": str(ROOT / "robots" / "fetch.yaml"),
                                           "scene": str(ROOT / "scenes" / "box.yaml"), "start": "home",
                                           "goal": goal}))
        engine = NativeEngine()
        spec = engine.registry().get("RRTConnect")
        print(f"# Fetch, Box, goal 0.05 rad from the start; RRTConnect; {args.runs} runs per side; "
              "load average %.2f %.2f %.2f" % os.getloadavg())
        for side in ("mesh", "vamp", "mesh", "vamp"):
            job = PlanningJob(problems=[str(problem)], planner="RRTConnect", budget=args.budget, collision=side, seed=0)
            prep = engine.prepare(str(problem), job.representation, job.octomap_resolution, side)
            make, wall, cpu = [], [], []
            for i in range(args.runs):
                _native.set_seed(i + 1)
                c0 = time.thread_time()
                planning = engine._planning(prep, job, spec, {})
                c1 = time.thread_time()
                r = planning.run(args.budget, False, 1.0, False, False)
                c2 = time.thread_time()
                if r["status"] != "exact":
                    sys.exit(f"{side}: run {i} did not solve the one-edge problem ({r['status']})")
                make.append(c1 - c0)
                wall.append(r["time"])
                cpu.append(c2 - c1)
            c0, w0 = time.thread_time(), time.perf_counter()
            records = list(engine.run(job))
            job_cpu, job_wall = time.thread_time() - c0, time.perf_counter() - w0
            med = statistics.median
            print(f"{side}: Planning() {med(make) * 1e6:6.0f} us CPU; run() {med(wall) * 1e6:6.0f} us wall, "
                  f"{med(cpu) * 1e6:6.0f} us CPU, {r['checks']} checks; a speed job of {args.budget:g} s: "
                  f"{len(records)} runs, {job_cpu / len(records) * 1e6:6.0f} us CPU and "
                  f"{job_wall / len(records) * 1e6:6.0f} us wall per run", flush=True)
    print("(load average at the end %.2f %.2f %.2f)" % os.getloadavg())


if __name__ == "__main__":
    main()
