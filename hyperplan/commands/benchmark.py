"""``hyperplan benchmark PROBLEMS... --config A.yaml --config B.yaml``: compare fixed configurations."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..engines.describe import resolve_engine
from ..engines.vamp_check import require_vamp
from ..errors import UserError
from ..executors.dask_address import probe_scheduler
from ..experiments.benchmark import (check_problem, problem_files, read_configs, run_benchmark, summarize,
                                     validate_configs)
from ..experiments.benchmark_report import write_outputs
from ..planning.job import COLLISION_MODELS
from ..study.losses import DEFAULT_Q
from .plan import parse_params


def register(sub) -> None:
    p = sub.add_parser("benchmark")
    p.add_argument("problems", nargs="+", metavar="PROBLEM", help="problem files or folders of them")
    p.add_argument("--config", action="append", default=[], metavar="CONFIG.yaml",
                   help="a configuration file (as optimize writes best.yaml); repeatable")
    p.add_argument("--planner", default=None, help="also benchmark this planner (with --param)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="parameter of --planner, repeatable")
    p.add_argument("--repeats", type=int, default=1,
                   help="repetitions of each configuration on each problem (default 1)")
    p.add_argument("--runs", dest="repeats", type=int, default=argparse.SUPPRESS,
                   help=argparse.SUPPRESS)  # this option's name until --runs came to mean convergence runs in plan
    p.add_argument("--time", "--budget", type=float, default=10.0,
                   help="time limit t of each run, seconds (default 10)")
    p.add_argument("--q", type=float, default=DEFAULT_Q, help="quantile of planning time to report (default 0.7)")
    p.add_argument("--every", type=int, default=1, metavar="K",
                   help="take every K-th problem of each folder (default: all)")
    p.add_argument("--output", "--out", default="runs/benchmark", help="output folder (default runs/benchmark)")
    p.add_argument("--engine", default="auto", choices=["auto", "python", "native"],
                   help="planning engine (default auto = native when built)")
    p.add_argument("--collision", default="mesh", choices=list(COLLISION_MODELS),
                   help="the robot's collision model: mesh (exact), spheres or vamp (native engine; "
                        "vamp: VAMP's Fetch, Baxter, Panda, UR5, not conservative: docs/vamp.md)")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core)")
    p.add_argument("--dask-scheduler", default=None, metavar="ADDRESS", help="run on this Dask scheduler's workers")
    p.add_argument("--force-new", action="store_true", help="start over; the old store is moved aside")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.repeats < 1:
        raise UserError(f"--repeats: expected at least 1, got {args.repeats}")
    if not args.time > 0:
        raise UserError(f"--time: expected a positive number of seconds, got {args.time}")
    if not 0 < args.q <= 1:
        raise UserError(f"--q: expected a number in (0, 1], got {args.q}")
    if args.every < 1:
        raise UserError(f"--every: expected at least 1, got {args.every}")
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers: expected at least 1, got {args.workers}")
    engine = resolve_engine(args.engine)
    if args.collision != "mesh" and engine != "native":
        raise UserError(f"--collision {args.collision}: needs the native engine (--engine native), not {engine}")
    configs = validate_configs(read_configs(args.config, args.planner, parse_params(args.param)), engine)
    files = problem_files(args.problems, args.every)
    if args.collision == "vamp":
        require_vamp(engine, files)
    problems = [check_problem(f) for f in files]
    ids = [p.id for p in problems]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise UserError(f"two problem files share the id {dup[0]}; benchmark them separately",
                        file=next(p.path for p in problems if p.id == dup[0]), field="id")
    invalid = [p for p in problems if p.invalid]
    for p in invalid:
        print(f"invalid problem {p.path}: {p.invalid}")
    if args.dask_scheduler:
        probe_scheduler(args.dask_scheduler)   # a bad address is refused before the banner, as in optimize
    output = Path(args.output)
    print(f"benchmarking {len(configs)} configuration(s) on {len(problems) - len(invalid)} problem(s) "
          f"({len(invalid)} invalid), {args.repeats} repetition(s) each, t = {args.time:g} s, engine {engine}, output {output}")
    counts = run_benchmark(configs, problems, time=args.time, runs=args.repeats, output=output, engine=engine,
                           workers=args.workers or os.cpu_count() or 1, scheduler=args.dask_scheduler,
                           collision=args.collision, force_new=args.force_new)
    summary = summarize(output, problems, configs, time=args.time, q=args.q)
    paths = write_outputs(output, summary, problems, configs, time=args.time, q=args.q, runs=args.repeats)
    for c in configs:
        s = summary["classes"].get((c.label, "all"))
        if s:
            rejected = (f"; {s['invalid_paths']} solution(s) rejected by re-validation on the meshes"
                        if args.collision == "vamp" else "")
            print(f"{c.label}: solved {s['solved']}/{s['runs']} runs, median time "
                  f"{s['median_time'] if s['median_time'] is None else round(s['median_time'], 3)} s{rejected}")
    print(f"{counts['new']} new run(s) of {counts['runs']}; written: " + ", ".join(str(p) for p in paths.values()))
    return 0
