"""MotionBenchMaker Fetch with collision: vamp against meshes: default RRTConnect and the quickstart's tuned one.

    python benchmarks/planning_vamp.py MBM_DIR [--every 5] [--time 10] [--seed 0] [--sets box,cage]

MBM_DIR holds the sets imported by ``hyperplan problems import-mbm --robot
fetch --out MBM_DIR`` (one folder per set). Every ``--every``-th problem of
each set is planned once per configuration (OMPL's default RRTConnect, and
``configs/tuned/quickstart_bkpiece1.yaml``) on each side, meshes and VAMP,
in this one process (native engine), the order of the sides alternating per
problem so that machine load hits both alike.

Every path VAMP finds is re-validated on the meshes (the native FCL checker)
at the motion validator's resolution (``1x``, the default of collision: vamp)
and 10 times finer (``10x``). Prints per set and overall, per configuration:
solved counts, median solve times (unsolved runs count as the time limit),
the ratio mesh / vamp, how many VAMP paths the meshes reject, VAMP's median
when a rejected path counts as unsolved, and then every rejected path
(problem, where, what touches what): none is left out.

Beside each median solve time (the record's wall-clock time) it prints the
median CPU time of the planning thread for the same runs (``cpu``: the
Planning object's construction, the solve and the record, problem loading
excluded; an unsolved run counts as the time limit). On a shared machine a
run of a few milliseconds is often preempted, so its wall time is mostly
other processes' time; the CPU time is not, and it is measured alike on both
sides. Each problem is loaded (``Engine.prepare``) before either side is
timed.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from mbm_sets import add_arguments, problem_sets  # noqa: E402


def median(times: list[float]) -> float:
    return float(np.median(times)) if times else math.nan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(parser, every=5)
    parser.add_argument("--configs", default="RRTConnect,tuned", help="RRTConnect, tuned or both (default)")
    args = parser.parse_args()

    from hyperplan.config_file import read_planner_config
    from hyperplan.engines.native import NativeEngine
    from hyperplan.job import PlanningJob
    from hyperplan.validation import PathValidator

    planner, params = read_planner_config(ROOT / "configs" / "tuned" / "quickstart_bkpiece1.yaml")
    configs = {"RRTConnect": ("RRTConnect", {}), "tuned": (planner, dict(params))}
    configs = {k: configs[k] for k in args.configs.split(",")}
    engine = NativeEngine()
    validators = {"1x": PathValidator("native", 1.0), "10x": PathValidator("native", 10.0)}
    rejected: list[str] = []
    sides = ("mesh", "vamp")
    totals = {c: {"mesh": [], "vamp": [], "vamp_valid": [], "cpu_mesh": [], "cpu_vamp": [],
                  "solved": {s: 0 for s in ("mesh", "vamp", "vamp_valid")},
                  "rej": {"1x": 0, "10x": 0}, "crash": {s: 0 for s in sides}, "invalid": {s: 0 for s in sides},
                  "n": 0}
              for c in configs}
    t_start = time.time()
    print(f"# {len(configs)} configuration(s): " + "; ".join(f"{k} = {p} {q or ''}" for k, (p, q) in configs.items())
          + f"; t = {args.time:g} s, one run per problem and side, seed {args.seed}; "
          + "load average %.2f %.2f %.2f" % os.getloadavg())
    for name, files in problem_sets(args):
        per = {c: {"mesh": [], "vamp": [], "vamp_valid": [], "cpu_mesh": [], "cpu_vamp": [],
                   "solved": {s: 0 for s in ("mesh", "vamp", "vamp_valid")},
                   "rej": {"1x": 0, "10x": 0}} for c in configs}
        for k, path in enumerate(files):
            for cname, (pl, pp) in configs.items():
                order = sides if k % 2 == 0 else sides[::-1]
                for side in order:
                    job = PlanningJob(problems=[str(path)], planner=pl, params=pp, budget=args.time, max_runs=1,
                                      collision=side, seed=args.seed, paths=side == "vamp")
                    engine.prepare(str(path), job.representation, job.octomap_resolution, side)
                    cpu = time.thread_time()
                    rec = list(engine.run(job))[-1]
                    cpu = time.thread_time() - cpu
                    t = rec.time if rec.status == "exact" else args.time
                    per[cname][f"cpu_{side}"].append(cpu if rec.status == "exact" else args.time)
                    T = totals[cname]
                    T["crash"][side] += rec.status == "crash"
                    T["invalid"][side] += rec.status in ("invalid_start", "invalid_goal")
                    per[cname][side].append(t)
                    per[cname]["solved"][side] += rec.status == "exact"
                    if side != "vamp":
                        continue
                    kept = engine.take_path(rec.problem, rec.run)
                    ok = rec.status == "exact"
                    if ok and kept is not None:
                        for label, v in validators.items():
                            verdict = v.check(str(path), kept["raw"])
                            if not verdict.valid:
                                per[cname]["rej"][label] += 1
                                rejected.append(f"{cname} {rec.problem} [{label}]: segment {verdict.segment} at "
                                                f"{verdict.fraction:.3f}: {verdict.contact}")
                                if label == "1x":
                                    ok = False
                    per[cname]["vamp_valid"].append(t if ok else args.time)
                    per[cname]["solved"]["vamp_valid"] += ok
        for cname, P in per.items():
            T = totals[cname]
            T["n"] += len(files)
            for key in ("mesh", "vamp", "vamp_valid", "cpu_mesh", "cpu_vamp"):
                T[key] += P[key]
            for key in P["solved"]:
                T["solved"][key] += P["solved"][key]
            for label in P["rej"]:
                T["rej"][label] += P["rej"][label]
            print(line(f"{name} {cname}", len(files), P), flush=True)
    print()
    for cname, T in totals.items():
        print(line(f"all {cname}", T["n"], T) + f"; crashes mesh {T['crash']['mesh']}, vamp {T['crash']['vamp']}; "
              f"invalid start/goal mesh {T['invalid']['mesh']}, vamp {T['invalid']['vamp']}")
    print(f"(wall {time.time() - t_start:.0f} s; load average at the end %.2f %.2f %.2f)" % os.getloadavg())
    print(f"\n{len(rejected)} VAMP path(s) rejected on the meshes:")
    for r in rejected:
        print(f"  {r}")
    for v in validators.values():
        v.close()


def line(label: str, n: int, P: dict) -> str:
    m, v, vv = median(P["mesh"]), median(P["vamp"]), median(P["vamp_valid"])
    cm, cv = median(P["cpu_mesh"]), median(P["cpu_vamp"])
    s = P["solved"]
    return (f"{label:28s} {n:3d} problems; mesh: solved {s['mesh']}, median {m * 1e3:8.1f} ms (cpu {cm * 1e3:8.1f}); "
            f"vamp: solved {s['vamp']}, median {v * 1e3:7.2f} ms (cpu {cv * 1e3:7.2f}); ratio {m / v:6.1f}x "
            f"(cpu {cm / cv:6.1f}x); "
            f"rejected on meshes {P['rej']['1x']} (1x), {P['rej']['10x']} (10x); "
            f"vamp with mesh-valid paths: solved {s['vamp_valid']}, median {vv * 1e3:7.2f} ms, ratio {m / vv:6.1f}x")


if __name__ == "__main__":
    main()
