"""``hyperplan plan``: run one planner configuration on problems, in a worker process."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from ..config_file import read_planner_config
from ..engines import ENGINES
from ..errors import UserError
from ..executors.process import WorkerProcess
from ..job import REPRESENTATIONS, MODES, PlanningJob
from ..problem import load_problem
from ..robot.model import RobotModel
from ..status import Status


def register(sub) -> None:
    p = sub.add_parser("plan", help="run one planner configuration on one or more problems")
    p.add_argument("problems", nargs="+", metavar="PROBLEM.yaml")
    p.add_argument("--planner", default=None, help="OMPL planner name (default RRTConnect)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="planner parameter, repeatable (e.g. --param range=1.5)")
    p.add_argument("--config", default=None, metavar="BEST.yaml",
                   help="take planner and parameters from a configuration file (as written by optimize)")
    p.add_argument("--time", type=float, default=10.0, help="time budget t per problem, seconds")
    p.add_argument("--mode", choices=list(MODES), default="speed",
                   help="speed: re-plan until t is used; convergence: --runs runs of t/runs")
    p.add_argument("--runs", type=int, default=10, help="runs in convergence mode")
    p.add_argument("--once", action="store_true", help="plan once per problem instead of re-planning")
    p.add_argument("--simplify", action="store_true", help="simplify solution paths")
    p.add_argument("--engine", default="auto", choices=list(ENGINES))
    p.add_argument("--representation", default="mesh", choices=list(REPRESENTATIONS))
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def parse_params(items: list[str]) -> dict[str, str]:
    params = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"--param: expected NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        params[k.strip()] = v.strip()
    return params


def check_problems(paths: list[str]):
    """Load each problem here, so a bad file or a colliding start fails before any worker starts."""
    loaded = []
    for path in paths:
        problem = load_problem(path)
        for note in problem.notes:
            print(f"note: {note}", file=sys.stderr)
        checker = RobotModel(problem.robot, problem.other_joints).checker(problem.scene.obstacles)
        for field, q in (("start", problem.start), ("goal", problem.goal)):
            contact = checker.contact(q)
            if contact:
                raise UserError(f"the {field} state is in collision ({contact})", file=path,
                                field=field if not Path(path).read_text().count("request:") else "request")
        loaded.append(problem)
    return loaded


def run(args) -> int:
    planner, params = args.planner, {}
    if args.config:
        planner_cfg, params = read_planner_config(args.config)
        planner = planner or planner_cfg
    params.update(parse_params(args.param))
    planner = planner or "RRTConnect"
    problems = check_problems(args.problems)
    job = PlanningJob(problems=[str(p) for p in args.problems], planner=planner, params=params,
                      budget=args.time, mode=args.mode, runs=args.runs, max_runs=1 if args.once else 1000,
                      representation=args.representation, simplify=args.simplify)
    worker = WorkerProcess(engine=args.engine)
    try:
        outcome = worker.run(job)
    finally:
        worker.close()
    by_problem: dict[str, list] = {p.id: [] for p in problems}
    for r in outcome.records:
        by_problem.setdefault(r.problem, []).append(r)
    summary = {"planner": planner, "params": params, "time_budget": args.time, "status": outcome.status.value,
               "message": outcome.message, "problems": {}}
    for pid, recs in by_problem.items():
        solved = [r for r in recs if r.status == "exact"]
        summary["problems"][pid] = {
            "runs": len(recs), "solved": len(solved),
            "time": float(np.median([r.time for r in solved])) if solved else None,
            "length": float(np.median([r.length for r in solved])) if solved else None,
            "simplified_length": (float(np.median([r.simplified_length for r in solved]))
                                  if solved and solved[0].simplified_length is not None else None),
            "records": [r.to_dict() for r in recs],
        }
    first = next(iter(summary["problems"].values()))
    summary.update(solved=first["solved"] > 0, time=first["time"], length=first["length"])
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"{planner} {params or ''} on {len(problems)} problem(s), t = {args.time:g} s, {outcome.status.value}"
              + (f": {outcome.message}" if outcome.message else ""))
        for pid, s in summary["problems"].items():
            if s["solved"]:
                extra = f", simplified {s['simplified_length']:.2f}" if s["simplified_length"] else ""
                print(f"  {pid}: solved {s['solved']}/{s['runs']} runs; median time {s['time']:.3f} s, "
                      f"length {s['length']:.2f}{extra}")
            else:
                last = s["records"][-1] if s["records"] else None
                why = f"{last['status']}, goal distance {last['goal_distance']}" if last else "no runs"
                print(f"  {pid}: not solved ({why})")
    return 0 if outcome.status == Status.SUCCESS else 1
