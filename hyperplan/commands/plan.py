"""``hyperplan plan``: run one planner configuration on problems, in a worker process.

Exit status: 0 when every problem was planned (solved or not); 1 when the
planning job itself failed (TIMEOUT, CRASHED, MEMOUT); 2 for bad input (a
file, an option); 3 when some problems could not be planned because their
start or goal state is in collision: each is reported with its status
(INVALID_START/INVALID_GOAL; ``invalid_start``/``invalid_goal`` in ``--json``)
and reason, the others are planned.
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from ..constants import VAMP_PADDING
from ..engines import ENGINES
from ..engines.vamp_check import require_vamp
from ..errors import UserError
from ..executors.base import Outcome
from ..executors.process import WorkerProcess
from ..planning.job import COLLISION_MODELS, DEFAULT_OCTOMAP_RESOLUTION, DEFAULT_SEGMENT_FRACTION, MODES, REPRESENTATIONS, PlanningJob
from ..planning.paths import SolutionPath, write_path
from ..planning.records import shown
from ..planning.statuses import Status
from ..planning.validation import DEFAULT_FACTOR, VAMP_FACTOR, other_checker
from ..planning.validation_cost import ValidationProgress
from ..problems.check import ProblemChecker, out_of_limits
from ..problems.problem import JointLimitError, load_problem
from ..study.best_config import read_planner_config
from ..study.comparison import side_of, too_easy

#: exit status of ``plan`` when some problems were not planned (start or goal in collision)
EXIT_INVALID_PROBLEMS = 3


def register(sub) -> None:
    p = sub.add_parser("plan")
    p.add_argument("problems", nargs="+", metavar="PROBLEM.yaml", help="problem files to plan on")
    p.add_argument("--planner", default=None, help="OMPL planner name (default RRTConnect)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="planner parameter, repeatable (e.g. --param range=1.5)")
    p.add_argument("--config", default=None, metavar="BEST.yaml",
                   help="take planner and parameters from a configuration file (as written by optimize)")
    p.add_argument("--time", "--budget", type=float, default=10.0,
                   help="time budget t per problem, seconds (default 10)")
    p.add_argument("--mode", choices=list(MODES), default="speed",
                   help="speed: re-plan until t is used; convergence: --runs runs of t/runs")
    p.add_argument("--runs", type=int, default=PlanningJob.runs, help="runs in convergence mode")
    p.add_argument("--once", action="store_true", help="plan once per problem instead of re-planning")
    p.add_argument("--simplify", action="store_true", help="simplify solution paths")
    p.add_argument("--engine", default="auto", choices=list(ENGINES),
                   help="planning engine: native (our C++ extension), python (the ompl wheel), "
                        "auto = native when built (default)")
    p.add_argument("--representation", default="mesh", choices=list(REPRESENTATIONS),
                   help="the scene as its meshes and primitives (default) or as an octomap of them "
                        f"({DEFAULT_OCTOMAP_RESOLUTION:g} m cells)")
    p.add_argument("--collision", default="mesh", choices=list(COLLISION_MODELS),
                   help="the robot's collision model: mesh (exact), spheres (native engine) or vamp (VAMP's "
                        "Fetch, Baxter, Panda, UR5 on the native engine; solutions re-validated on the meshes "
                        "unless --no-validate: docs/vamp.md)")
    p.add_argument("--vamp-padding", type=float, default=VAMP_PADDING, metavar="M",
                   help=f"with --collision vamp: grow every obstacle by M metres before VAMP checks it "
                        f"(default {VAMP_PADDING:g}; 0: VAMP's scene as it is)")
    p.add_argument("--no-vamp-self-check", action="store_true",
                   help="with --collision vamp: leave self-collisions to VAMP's spheres alone (by default "
                        "they are checked again with our sphere model, confirmed on the meshes)")
    p.add_argument("--vamp-eager", action="store_true",
                   help="with --collision vamp: run the self check on every state from the start (by default "
                        "it is lazy: a run that stops at its first solution checks the solution path, and "
                        "plans again with the self check on every state only if that path self-collides)")
    p.add_argument("--seed", type=int, default=0,
                   help="seed of the planner's random numbers: the same seed plans the same paths "
                        "(each run is seeded from it, the problem and the run index; default 0)")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object: the summary per problem (add --records for every run record)")
    p.add_argument("--records", action="store_true", help="with --json: include every run record")
    add_run_arguments(p)
    add_path_arguments(p)
    p.set_defaults(func=run)


def add_run_arguments(p) -> None:
    g = p.add_argument_group("run-config settings that change a plan (as an optimize run plans: see "
                             "hyperplan.study.reproduce, whose command optimize and report print)")
    g.add_argument("--segment-fraction", type=float, default=DEFAULT_SEGMENT_FRACTION, metavar="F",
                   help="longest valid segment as a fraction of the state space's extent (the run config's "
                        f"segment_fraction; default {DEFAULT_SEGMENT_FRACTION:g}; `hyperplan robot check` "
                        "says what it is in radians)")
    g.add_argument("--max-runs", type=int, default=None, metavar="N",
                   help="bound on re-planning within t (the run config's max_runs; default 1000, 1 with --once)")
    g.add_argument("--simplify-time", type=float, default=1.0, metavar="S",
                   help="seconds of path simplification with --simplify (the run config's simplify_time; "
                        "default 1)")
    g.add_argument("--octomap-resolution", type=float, default=DEFAULT_OCTOMAP_RESOLUTION, metavar="M",
                   help="voxel size in metres with --representation octomap (the run config's "
                        f"octomap_resolution; default {DEFAULT_OCTOMAP_RESOLUTION:g})")
    g.add_argument("--job-id", default="", metavar="ID",
                   help="the job id whose seeds to replay (evaluations.csv's job_id): every run's seed "
                        "follows from --seed, the job id, the problem and the run index")


def add_path_arguments(p) -> None:
    g = p.add_argument_group("solution paths and their re-validation")
    g.add_argument("--path", default=None, metavar="OUT",
                   help="write the best run's path (the shortest valid solution) to OUT (.yaml or .json)")
    g.add_argument("--path-all", default=None, metavar="DIR",
                   help="write every solved run's path to DIR/<problem>-run<k>.yaml")
    g.add_argument("--format", default="hyperplan", choices=["hyperplan", "moveit"],
                   help="hyperplan: joint waypoints with joint names; moveit: a RobotTrajectory YAML, "
                        "timed under the velocity limits (as the D_q duration)")
    g.add_argument("--path-kind", default=None, choices=["raw", "simplified"],
                   help="the planner's path or the simplified one (default: simplified with --simplify, "
                        "else raw; simplified turns on --simplify)")
    g.add_argument("--with-path", action="store_true",
                   help="with --json: put each problem's best path in the JSON output")
    g.add_argument("--validate", action="store_true",
                   help="re-validate every solution with the other engine's checker at a finer resolution; "
                        "an invalid one counts as unsolved (status INVALID_PATH); its time is outside the "
                        "budget, shown as it goes and at the end")
    g.add_argument("--no-validate", action="store_true",
                   help="with --collision vamp: do not re-validate solutions on the meshes (on by default)")
    g.add_argument("--validation-factor", type=float, default=None,
                   help="how many times finer than the motion validator to re-check (default 10; "
                        "1 for --collision vamp, the meshes at the planner's resolution)")


def validation_defaults(args) -> None:
    """--validate and --validation-factor as given, or their defaults for the collision model:
    collision: vamp re-validates on the meshes unless --no-validate."""
    vamp = getattr(args, "collision", "mesh") == "vamp"
    if args.no_validate and args.validate:
        raise UserError("--validate and --no-validate contradict each other")
    if args.no_validate and not vamp:
        raise UserError("--no-validate: only with --collision vamp (validation is off otherwise)")
    args.validate = args.validate or (vamp and not args.no_validate)
    if args.validation_factor is None:
        args.validation_factor = VAMP_FACTOR if vamp else DEFAULT_FACTOR
    if not args.validation_factor >= 1:
        raise UserError(f"--validation-factor: expected a number >= 1, got {args.validation_factor:g}")


def parse_params(items: list[str]) -> dict[str, str]:
    params = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"--param: expected NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        params[k.strip()] = v.strip()
    return params


def check_problems(paths: list[str]):
    """Load every problem (a bad file is a UserError) and split off those whose start or goal
    is in collision or outside the joint limits: ``(plannable problems, invalid ones)``, each
    invalid one with its reason."""
    checker = ProblemChecker()
    valid, invalid = [], []
    for path in paths:
        try:
            problem = load_problem(path)
        except JointLimitError as exc:  # unplannable like a state in collision: reported, the rest planned
            invalid.append(out_of_limits(exc, path))
            continue
        for note in problem.notes:
            print(f"note: {note}", file=sys.stderr)
        bad = checker.check(problem)
        (invalid if bad else valid).append(bad or problem)
    return valid, invalid


def path_kind(args, problems) -> str:
    """raw or simplified; checks the path options before any planning."""
    kind = args.path_kind or ("simplified" if args.simplify else "raw")
    if args.path and len(problems) > 1:
        raise UserError("takes one problem (the best run's path); use --path-all DIR for several",
                        field="--path")
    if args.with_path and not args.json:
        raise UserError("goes with --json", field="--with-path")
    if args.path and args.format == "moveit" and Path(args.path).suffix.lower() == ".json":
        raise UserError("a MoveIt trajectory is written as YAML; use a .yaml file name", field="--path")
    return kind


def _robot(problems, pid: str):
    return next(p.robot for p in problems if p.id == pid)


def _solution_paths(outcome, problems, planner: str, engine: str, kind: str) -> dict[str, list]:
    """Per problem, the solutions' paths of ``kind``: valid ones first, shortest first.

    Runs that failed re-validation come last, with ``status: invalid_path``
    and the verdicts in the file (for ``--path-all``; never the best path).
    """
    out: dict[str, list] = {}
    for rec in outcome.records:
        got = outcome.paths.get((rec.problem, rec.run))
        if rec.status not in ("exact", "invalid_path") or not got or got.get(kind) is None:
            continue
        robot = _robot(problems, rec.problem)
        extra = {"status": rec.status}
        if (rec.problem, rec.run) in outcome.validations:
            extra["validation"] = outcome.validations[(rec.problem, rec.run)]
        out.setdefault(rec.problem, []).append(SolutionPath(robot.name, list(robot.joints), got[kind], kind=kind,
                                                            problem=rec.problem, planner=planner, engine=engine,
                                                            run=rec.run, extra=extra))
    for paths in out.values():
        paths.sort(key=lambda p: (p.extra["status"] != "exact", p.length(), p.run))
    return out


def _write_paths(args, problems, best_paths: dict[str, list]) -> list[str]:
    lines = []
    if args.path:
        pid = problems[0].id
        if best_paths.get(pid) and best_paths[pid][0].extra["status"] == "exact":
            write_path(best_paths[pid][0], args.path, _robot(problems, pid), args.format)
            lines.append(f"wrote {args.path} (run {best_paths[pid][0].run}, {best_paths[pid][0].kind})")
        else:
            lines.append(f"no path written to {args.path}: {pid} has no valid solution")
    if args.path_all:
        n = 0
        for pid, paths in best_paths.items():
            for p in sorted(paths, key=lambda p: p.run):
                write_path(p, Path(args.path_all) / f"{pid}-run{p.run}.yaml", _robot(problems, pid), args.format)
                n += 1
        lines.append(f"wrote {n} path(s) to {args.path_all}")
    return lines


def _seconds(t: float) -> str:
    return f"{t * 1e3:.3g} ms" if t < 0.01 else f"{t:.3f} s"


def run(args) -> int:
    planner, params = _planner_of(args)
    max_runs = _checked_args(args)
    problems, invalid = check_problems(args.problems)
    for bad in invalid:
        print(f"hyperplan: {bad.problem.file}: {bad.field}: {shown(bad.status)}: {bad.reason}; not planned",
              file=sys.stderr)
    kind = path_kind(args, args.problems)
    want_paths = bool(args.path or args.path_all or args.with_path)
    outcome, engine_name, progress = _plan(args, problems, planner, params, max_runs, kind, want_paths)
    by_problem: dict[str, list] = {p.id: [] for p in problems}
    for r in outcome.records:
        by_problem.setdefault(r.problem, []).append(r)
    summary = _summary(args, outcome, planner, params, max_runs, by_problem, invalid)
    best_paths = _solution_paths(outcome, problems, planner, engine_name, kind) if want_paths else {}
    written = _write_paths(args, problems, best_paths)
    if args.with_path:
        for pid, s in summary["problems"].items():
            best = [p for p in best_paths.get(pid, []) if p.extra["status"] == "exact"]
            s["path"] = best[0].to_dict(_robot(problems, pid).velocity_limits) if best else None
    first = next(iter(summary["problems"].values()))
    summary.update(solved=first["solved"] > 0, time=first["time"], length=first["length"])
    if args.validate and problems:
        summary["validation_seconds"] = progress.seconds
    if args.json:
        if not args.records:
            for s in summary["problems"].values():
                del s["records"]
        print(json.dumps(summary))
    else:
        _print_text(args, summary, outcome, planner, params, max_runs, problems, invalid, engine_name)
        for line in written:
            print(line)
        if args.validate and problems:
            print(progress.summary(args.time, len(problems)))
        if planner == "RRTConnect" and not params and by_problem:
            # the tuning baseline on these problems: say now if there is nothing to tune
            warning = too_easy(side_of("default", {"planner": planner}, None, by_problem, None, args.time))
            if warning:
                print(f"note: {warning}")
    if outcome.status != Status.SUCCESS:
        return 1
    return EXIT_INVALID_PROBLEMS if invalid else 0


def _planner_of(args) -> tuple[str, dict]:
    """The planner and its parameters: --config's, overridden by --planner and --param."""
    planner, params = args.planner, {}
    if args.config:
        planner_cfg, params = read_planner_config(args.config)
        planner = planner or planner_cfg
    params.update(parse_params(args.param))
    return planner or "RRTConnect", params


def _checked_args(args) -> int:
    """Refuse inconsistent or out-of-range options in one line; the runs per problem (max_runs)."""
    if not args.time > 0:
        raise UserError(f"--time: expected a positive number of seconds per problem, got {args.time:g}")
    if args.runs < 1:
        raise UserError(f"--runs: expected at least 1, got {args.runs}")
    if args.records and not args.json:
        raise UserError("--records: only with --json")
    validation_defaults(args)
    if args.collision == "vamp":
        require_vamp(args.engine, args.problems, args.representation)
    elif args.vamp_padding != VAMP_PADDING or args.no_vamp_self_check or args.vamp_eager:
        raise UserError("--vamp-padding, --no-vamp-self-check, --vamp-eager: only with --collision vamp")
    if not 0 <= args.vamp_padding <= 0.5:
        raise UserError(f"--vamp-padding: expected metres from 0 to 0.5, got {args.vamp_padding:g}")
    for name in ("segment_fraction", "simplify_time", "octomap_resolution"):
        if not getattr(args, name) > 0:
            raise UserError(f"--{name.replace('_', '-')}: expected a positive number, got {getattr(args, name):g}")
    if args.max_runs is not None and (args.max_runs < 1 or args.once):
        raise UserError("--max-runs: expected at least 1" if args.max_runs < 1 else "--max-runs: not with --once")
    return 1 if args.once else args.max_runs or 1000


def _plan(args, problems, planner: str, params: dict, max_runs: int, kind: str, want_paths: bool):
    """(outcome, engine name, validation progress) of the job on the plannable problems, in a worker."""
    if not problems:
        return Outcome(Status.SUCCESS, message="no problem could be planned: every start or goal is in "
                                               "collision (see above)"), args.engine, None
    job = PlanningJob(problems=[p.file for p in problems], planner=planner, params=params,
                      budget=args.time, mode=args.mode, runs=args.runs, max_runs=max_runs,
                      representation=args.representation, collision=args.collision,
                      octomap_resolution=args.octomap_resolution, segment_fraction=args.segment_fraction,
                      simplify=args.simplify or kind == "simplified", simplify_time=args.simplify_time,
                      paths=want_paths, validate_paths=args.validate, validation_factor=args.validation_factor,
                      seed=args.seed, id=args.job_id, vamp_padding=args.vamp_padding,
                      vamp_self_check=not args.no_vamp_self_check, vamp_lazy=not args.vamp_eager)
    worker = WorkerProcess(engine=args.engine)
    progress = ValidationProgress() if args.validate else None
    try:
        outcome = worker.run(job, on_record=progress)
    finally:
        worker.close()
    return outcome, worker.engine_name or args.engine, progress


def _summary(args, outcome, planner: str, params: dict, max_runs: int, by_problem: dict, invalid) -> dict:
    """What ``plan --json`` prints: the job's settings and, per problem, its runs and verdicts."""
    summary = {"planner": planner, "params": params, "time_budget": args.time, "seed": args.seed,
               "job_id": args.job_id, "segment_fraction": args.segment_fraction, "max_runs": max_runs,
               "status": outcome.status.value, "message": outcome.message, "engine": outcome.engine,
               "ompl_version": outcome.ompl_version, "representation": args.representation,
               "collision": args.collision,
               **({"vamp": {"padding": args.vamp_padding, "self_check": not args.no_vamp_self_check,
                            "lazy": not args.vamp_eager and not args.no_vamp_self_check}}
                  if args.collision == "vamp" else {}),
               "problems": {}}
    for pid, recs in by_problem.items():
        solved = [r for r in recs if r.status == "exact"]
        summary["problems"][pid] = {
            "runs": len(recs), "solved": len(solved),
            "time": float(np.median([r.time for r in solved])) if solved else None,
            "length": float(np.median([r.length for r in solved])) if solved else None,
            "simplified_length": (float(np.median([r.simplified_length for r in solved]))
                                  if solved and solved[0].simplified_length is not None else None),
            "statuses": dict(Counter(r.status for r in recs)),
            "records": [r.to_dict() for r in recs],
        }
        if args.validate:
            summary["problems"][pid]["invalid_paths"] = sum(r.status == "invalid_path" for r in recs)
            summary["problems"][pid]["invalid"] = [
                v for r in recs for v in outcome.validations.get((pid, r.run), []) if not v["valid"]]
    for bad in invalid:
        summary["problems"][bad.problem.id] = {"status": bad.status, "reason": bad.reason, "file": bad.problem.file,
                                               "runs": 0, "solved": 0, "time": None, "length": None,
                                               "simplified_length": None, "records": []}
    return summary


def _print_text(args, summary: dict, outcome, planner: str, params: dict, max_runs: int, problems, invalid,
                engine_name: str) -> None:
    """The human-readable form of ``summary``: one header line, then a line or more per problem."""
    engine = f"{outcome.engine} engine, OMPL {outcome.ompl_version}" if outcome.engine else "no engine started"
    count = f"{len(problems)} of {len(args.problems)}" if invalid else f"{len(problems)}"
    knobs = "".join([f", segment fraction {args.segment_fraction:g}"
                     if args.segment_fraction != DEFAULT_SEGMENT_FRACTION else "",
                     f", max runs {max_runs}" if max_runs not in (1, 1000) else "",
                     f", job id {args.job_id}" if args.job_id else ""])
    print(f"{planner} {params or ''} on {count} problem(s), t = {args.time:g} s, seed {args.seed}{knobs}, "
          f"{engine}, {outcome.status.value}" + (f": {outcome.message}" if outcome.message else ""))
    for pid, s in summary["problems"].items():
        if "reason" in s:
            print(f"  {pid}: {shown(s['status'])} ({s['reason']})")
        elif s["solved"]:
            extra = f", simplified {s['simplified_length']:.2f}" if s["simplified_length"] else ""
            print(f"  {pid}: solved {s['solved']}/{s['runs']} runs; median time {_seconds(s['time'])}, "
                  f"length {s['length']:.2f}{extra}")
        else:
            last = s["records"][-1] if s["records"] else None
            why = f"{shown(last['status'])}, goal distance {last['goal_distance']}" if last else "no runs"
            print(f"  {pid}: not solved ({why})")
        if args.validate and "invalid_paths" in s:
            print(f"  {pid}: {s['invalid_paths']} solution(s) failed re-validation "
                  f"({args.validation_factor:g}x finer, "
                  f"{other_checker(engine_name, args.collision)} checker)")
            for v in s["invalid"]:
                print(f"    {planner} on {pid}: {v['path']} path, segment {v['segment']} at "
                      f"{v['fraction']:.3f}: {v['contact']}")
