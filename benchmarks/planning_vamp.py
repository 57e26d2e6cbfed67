"""MotionBenchMaker Fetch with collision: vamp against meshes: default RRTConnect and the quickstart's tuned one.

    python benchmarks/planning_vamp.py MBM_DIR [--every 5] [--time 10] [--seed 0] [--sets box,cage]
                                       [--vamp vamp=0:0,vamp+pad+self=0.005:1]

MBM_DIR holds the sets imported by ``hyperplan problems import-mbm --robot
fetch --out MBM_DIR`` (one folder per set). Every ``--every``-th problem of
each set is planned once per configuration (OMPL's default RRTConnect, and
``configs/tuned/quickstart_bkpiece1.yaml``) on each side, meshes and one or
more VAMP sides (``--vamp``: VAMP as it is, and with the obstacles padded and
self-collisions checked again, collision: vamp's options), in this one process
(native engine), the order of the sides alternating per problem so that
machine load hits all alike.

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


#: VAMP sides: name -> (padding in metres, self-collision check)
DEFAULT_VARIANTS = "vamp=0:0,vamp+pad+self=0.005:1"


def variants(text: str) -> dict[str, tuple[float, bool | list[str], bool]]:
    """``NAME=PADDING:SELF[:MODE],...`` -> NAME: (padding, self check, lazy). SELF 0 (off), 1 or all
    (every pair), or link+link (their pairs); MODE ``lazy`` (the self check on the solution path,
    collision: vamp's default) or ``eager`` (on every state, the default here)."""
    out = {}
    for item in text.split(","):
        name, _, spec = item.partition("=")
        pad, _, rest = spec.partition(":")
        own, _, mode = rest.partition(":")
        own = own or "0"
        if mode not in ("", "lazy", "eager"):
            raise SystemExit(f"--vamp {item}: the third field is lazy or eager, not {mode!r}")
        out[name] = (float(pad), own != "0" if own in ("0", "1", "all") else own.split("+"), mode == "lazy")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(parser, every=5)
    parser.add_argument("--configs", default="RRTConnect,tuned", help="RRTConnect, tuned or both (default)")
    parser.add_argument("--vamp", default=DEFAULT_VARIANTS,
                        help="the VAMP sides, NAME=PADDING:SELF,... (PADDING metres; SELF 1: self-collisions "
                             f"checked again on our sphere model; default {DEFAULT_VARIANTS})")
    args = parser.parse_args()

    from hyperplan.study.best_config import read_planner_config
    from hyperplan.engines.native import NativeEngine
    from hyperplan.planning.job import PlanningJob
    from hyperplan.planning.validation import PathValidator
    from hyperplan.engines.vamp import VampOptions

    planner, params = read_planner_config(ROOT / "configs" / "tuned" / "quickstart_bkpiece1.yaml")
    configs = {"RRTConnect": ("RRTConnect", {}), "tuned": (planner, dict(params))}
    configs = {k: configs[k] for k in args.configs.split(",")}
    vamps = variants(args.vamp)
    engine = NativeEngine()
    validators = {"1x": PathValidator("native", 1.0), "10x": PathValidator("native", 10.0)}
    rejected: list[str] = []
    sides = ("mesh", *vamps)

    def fresh() -> dict:
        return {side: {"times": [], "valid_times": [], "cpu": [], "solved": 0, "valid": 0, "rej": {"1x": 0, "10x": 0},
                       "crash": 0, "invalid": 0} for side in sides}

    totals = {c: fresh() for c in configs}
    t_start = time.time()
    print(f"# {len(configs)} configuration(s): " + "; ".join(f"{k} = {p} {q or ''}" for k, (p, q) in configs.items())
          + f"; t = {args.time:g} s, one run per problem and side, seed {args.seed}; VAMP sides: "
          + ", ".join(f"{k} (padding {p:g} m, self check {'+'.join(o) if isinstance(o, list) else 'on' if o else 'off'}{', lazy' if lz else ''})" for k, (p, o, lz) in vamps.items())
          + "; load average %.2f %.2f %.2f" % os.getloadavg())
    for name, files in problem_sets(args):
        per = {c: fresh() for c in configs}
        for k, path in enumerate(files):
            for cname, (pl, pp) in configs.items():
                order = sides if k % 2 == 0 else sides[::-1]
                for side in order:
                    pad, own, lazy = vamps.get(side, (0.0, False, False))
                    job = PlanningJob(problems=[str(path)], planner=pl, params=pp, budget=args.time, max_runs=1,
                                      collision="mesh" if side == "mesh" else "vamp", seed=args.seed,
                                      paths=side != "mesh", vamp_padding=pad, vamp_self_check=own,
                                      vamp_lazy=lazy)
                    engine.prepare(str(path), job.representation, job.octomap_resolution, job.collision,
                                   VampOptions.of(job))
                    cpu = time.thread_time()
                    planned = list(engine.planned_runs(job))[-1]
                    cpu = time.thread_time() - cpu
                    rec = planned.record
                    t = rec.time if rec.status == "exact" else args.time
                    for P in (per[cname][side], totals[cname][side]):
                        P["crash"] += rec.status == "crash"
                        P["invalid"] += rec.status in ("invalid_start", "invalid_goal")
                    P = per[cname][side]
                    P["times"].append(t)
                    P["cpu"].append(cpu if rec.status == "exact" else args.time)
                    P["solved"] += rec.status == "exact"
                    ok = rec.status == "exact"
                    if side != "mesh":
                        kept = planned.path
                        if ok and kept is not None:
                            for label, v in validators.items():
                                verdict = v.check(str(path), kept.raw)
                                if not verdict.valid:
                                    P["rej"][label] += 1
                                    rejected.append(f"{side} {cname} {rec.problem} [{label}]: segment "
                                                    f"{verdict.segment} at {verdict.fraction:.3f}: {verdict.contact}")
                                    if label == "1x":
                                        ok = False
                    P["valid_times"].append(t if ok else args.time)
                    P["valid"] += ok
        for cname, P in per.items():
            for side in sides:
                T, S = totals[cname][side], P[side]
                for key in ("times", "valid_times", "cpu"):
                    T[key] += S[key]
                for key in ("solved", "valid"):
                    T[key] += S[key]
                for label in S["rej"]:
                    T["rej"][label] += S["rej"][label]
            print(f"{name} {cname} ({len(files)} problems)", flush=True)
            for line_ in lines(P, sides):
                print(line_, flush=True)
    print()
    for cname, T in totals.items():
        print(f"all {cname}")
        for line_ in lines(T, sides):
            print(line_)
        print("  crashes: " + ", ".join(f"{s} {T[s]['crash']}" for s in sides) + "; invalid start/goal: "
              + ", ".join(f"{s} {T[s]['invalid']}" for s in sides))
    print(f"(wall {time.time() - t_start:.0f} s; load average at the end %.2f %.2f %.2f)" % os.getloadavg())
    print(f"\n{len(rejected)} VAMP path(s) rejected on the meshes:")
    for r in rejected:
        print(f"  {r}")
    for v in validators.values():
        v.close()


def lines(P: dict, sides) -> list[str]:
    m, cm = median(P["mesh"]["times"]), median(P["mesh"]["cpu"])
    out = [f"  {'mesh':16s} solved {P['mesh']['solved']:3d}, median {m * 1e3:8.1f} ms (cpu {cm * 1e3:8.1f})"]
    for side in sides[1:]:
        S = P[side]
        v, vv, cv = median(S["times"]), median(S["valid_times"]), median(S["cpu"])
        out.append(f"  {side:16s} solved {S['solved']:3d}, median {v * 1e3:8.2f} ms (cpu {cv * 1e3:8.2f}), ratio "
                   f"{m / v:6.1f}x (cpu {cm / cv:6.1f}x); "
                   f"rejected on meshes {S['rej']['1x']} (1x), {S['rej']['10x']} (10x); mesh-valid: solved "
                   f"{S['valid']:3d}, median {vv * 1e3:8.2f} ms, ratio {m / vv:6.1f}x")
    return out


if __name__ == "__main__":
    main()
