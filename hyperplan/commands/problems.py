"""``hyperplan problems generate|import-mbm``: make problem sets (scene classes, MotionBenchMaker's)."""

from __future__ import annotations

from pathlib import Path

from ..experiments.difficulty import describe, measure_default
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION
from ..problems.generate import Settings, generate
from ..problems.mbm_import import import_mbm


def register(sub) -> None:
    p = sub.add_parser("problems")
    psub = p.add_subparsers(dest="problems_command", metavar="ACTION")

    g = psub.add_parser("generate", help="sample instances of a scene class (start home, goal by IK; no planner decides)")
    g.add_argument("--robot", required=True, help="robot key of the class file's robots: (fetch, baxter)")
    g.add_argument("--class", dest="class_name", required=True,
                   help="class name (scenes/classes/NAME.yaml: box, shelf, table, tall, narrow) or a class file")
    g.add_argument("--count", type=int, default=20, help="instances to keep (default 20)")
    g.add_argument("--seed", type=int, default=0, help="random seed (default 0); same seed, same files")
    g.add_argument("--output", "--out", required=True, help="output folder (created; a previous generated set there is replaced)")
    g.add_argument("--check-solvable", metavar="PLANNER[,PLANNER...]", default=None,
                   help="optional solvability check (off by default): keep an instance only if one of "
                        "these planners (Python engine; not the baseline RRTConnect) solves it within "
                        "--check-time, e.g. BKPIECE1,LBKPIECE1,PRM")
    g.add_argument("--check-time", type=float, default=10.0,
                   help="seconds each --check-solvable planner gets (default 10)")
    g.add_argument("--ik-restarts", type=int, default=100, help="random IK restarts per attempt (default 100)")
    g.add_argument("--max-attempts", type=int, default=None,
                   help="give up after this many sampled scenes (default max(100, 25 x count))")
    g.add_argument("--no-difficulty", action="store_true",
                   help="skip measuring default RRTConnect on the kept problems (<= 50 runs in <= 1 s each), "
                        "which warns when they are too easy to tune")
    g.add_argument("--moveit", action="store_true", help="also write MoveIt scene/request YAML under moveit/")
    g.add_argument("--octomap-resolution", type=float, default=DEFAULT_OCTOMAP_RESOLUTION, metavar="METRES",
                   help="reject an instance whose start or goal collides with the scene's octomap at this "
                        f"resolution (default {DEFAULT_OCTOMAP_RESOLUTION:g}, the run configs' default)")
    g.add_argument("--no-octomap-check", action="store_true",
                   help="keep instances whose start or goal collides in the octomap (meshes only)")
    g.add_argument("--valid-in", default="auto", metavar="MODEL[,MODEL]",
                   help="also reject an instance whose start or goal collides under these collision models "
                        "(spheres, vamp; native engine), or none; default auto: every one this machine can "
                        "check the robot with (the manifest's command names them)")
    g.set_defaults(func=run_generate)

    m = psub.add_parser("import-mbm", help="turn MotionBenchMaker's published problems into problem files")
    m.add_argument("--robot", required=True, help="fetch, baxter, panda or ur5 (the cached model's folder)")
    m.add_argument("--class", dest="class_name", default=None,
                   help="our class name (box, shelf, table, tall, narrow) or an MBM set name; default: all sets")
    m.add_argument("--output", "--out", default=None, help="output folder (default: mbm/ROBOT)")
    m.add_argument("--robot-file", default=None, help="robot YAML to plan with (default: robots/ROBOT.yaml)")
    m.add_argument("--limit", type=int, default=None, help="import only the first N problems of each set")
    m.add_argument("--check", action="store_true", help="also report how many starts and goals are valid for us")
    m.set_defaults(func=run_import)

    def no_action(args):
        p.print_help()
        return 2

    p.set_defaults(func=no_action)


def run_generate(args) -> int:
    s = Settings(robot=args.robot, class_name=args.class_name, count=args.count, seed=args.seed,
                 out=Path(args.output), ik_restarts=args.ik_restarts,
                 check_planners=tuple(p.strip() for p in (args.check_solvable or "").split(",") if p.strip()),
                 check_time=args.check_time,
                 max_attempts=args.max_attempts, moveit=args.moveit,
                 octomap_resolution=None if args.no_octomap_check else args.octomap_resolution,
                 valid_in=_models(args.valid_in))
    m = generate(s)
    print(f"{len(m['instances'])} problems in {args.output} ({m['attempts']} attempts)")
    if m["instances"] and not args.no_difficulty:
        files = sorted(str(p) for p in Path(args.output).glob("problem*.yaml"))
        for line in describe(measure_default(files)):
            print(line)
    return 0


def _models(text: str) -> tuple[str, ...] | None:
    if text == "auto":
        return None
    if text == "none":
        return ()
    return tuple(m.strip() for m in text.split(",") if m.strip())


def run_import(args) -> int:
    out = Path(args.output) if args.output else Path("mbm") / args.robot
    summary = import_mbm(args.robot, out, class_name=args.class_name, robot_file=args.robot_file,
                         limit=args.limit, check=args.check)
    for name, info in summary.items():
        line = f"{name}: {info['count']} problems in {info['folder']}"
        if "valid" in info:
            line += f" ({info['valid']} valid at start and goal for us)"
        print(line)
    return 0
