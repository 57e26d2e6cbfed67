"""``hyperplan export moveit|ompl-benchmark``: results in MoveIt's and OMPL's formats."""

from __future__ import annotations

import sys
from pathlib import Path

from ..engines.describe import engine_registry
from ..errors import UserError
from ..exports.moveit import export_moveit
from ..exports.ompl_log import export_store
from ..problems.sets import problem_robot
from ..robot.description import load_robot
from ..study.best_config import read_planner_config
from ..study.config import RUN_CONFIG, load_run
from ..yamlio import Fields, load_yaml


def register(sub) -> None:
    p = sub.add_parser("export")
    esub = p.add_subparsers(dest="export_command", metavar="FORMAT", required=True)
    m = esub.add_parser("moveit", help="a configuration as ompl_planning.yaml entries for MoveIt")
    m.add_argument("config", metavar="BEST.yaml", help="a configuration file (as optimize writes best.yaml)")
    m.add_argument("--group", default=None,
                   help="MoveIt planning group (default: the robot YAML's group)")
    m.add_argument("--name", default=None, help="name of the planner configuration (default HyperPlan<planner>)")
    m.add_argument("--robot", default=None, metavar="ROBOT.yaml",
                   help="the robot (default: the robot of the run that wrote BEST.yaml)")
    m.add_argument("--output", "--out", default=None,
                   help="file to write (default: ompl_planning.yaml beside BEST.yaml; - prints it)")
    m.set_defaults(func=run_moveit)
    o = esub.add_parser("ompl-benchmark",
                        help="a run's records as an OMPL benchmark log (ompl_benchmark_statistics.py, Planner Arena)")
    o.add_argument("run_dir", metavar="RUN_DIR", help="a directory holding hyperplan.sqlite")
    o.add_argument("--output", "--out", default=None, metavar="DIR",
                   help="folder for the logs, one per problem and budget (default RUN_DIR/ompl_benchmark)")
    o.set_defaults(func=run_ompl_log)


def _robot_of(config_path: Path, robot: str | None, source: str | None):
    """(robot description, the source run's config or None): --robot, else the run that wrote the file."""
    if robot:
        return load_robot(robot, require_allowed=False), None
    if (config_path.parent / RUN_CONFIG).is_file():   # best.yaml in its run folder
        source = str(config_path.parent)
    if not source:
        raise UserError("no source run recorded in the file: give --robot ROBOT.yaml", file=str(config_path),
                        field="source")
    try:
        cfg = load_run(source)
    except UserError as err:
        raise UserError(f"cannot read the source run ({err}); give --robot ROBOT.yaml",
                        file=str(config_path), field="source") from None
    path = cfg.robot or (problem_robot(cfg.problems[0]) if cfg.problems else None)
    if not path:
        raise UserError("the source run names no robot: give --robot ROBOT.yaml", file=str(config_path),
                        field="source")
    return load_robot(path, require_allowed=False), cfg


def _checked(path: Path, planner: str, params: dict) -> dict:
    """The parameters parsed by the planner registry: a typo is an error, not a setting MoveIt ignores."""
    registry = engine_registry("auto")
    if planner not in registry:
        return params   # a planner this engine lacks: exported as given (export_moveit notes MoveIt's view)
    try:
        return registry.get(planner).parse_params(params)
    except UserError as err:
        raise UserError(err.detail, file=str(path), field="params") from None


def run_moveit(args) -> int:
    path = Path(args.config)
    planner, params = read_planner_config(path)
    params = _checked(path, planner, params)
    source = Fields(load_yaml(path), path).get("source")
    desc, cfg = _robot_of(path, args.robot, source if isinstance(source, str) else None)
    group = args.group or desc.group
    if not group:
        raise UserError("the robot names no MoveIt group: give --group G", file=desc.file, field="group")
    export = export_moveit(planner, params, group=group, name=args.name,
                           projection_joints=[desc.joints[i] for i in desc.projection_joints],
                           end_effector=desc.end_effector,
                           segment_fraction=cfg.segment_fraction if cfg is not None else None)
    text = export.text(str(path))
    for note in export.notes:
        print(f"note: {note}", file=sys.stderr)
    if args.output == "-":
        sys.stdout.write(text)
        return 0
    out = Path(args.output) if args.output else path.with_name("ompl_planning.yaml")
    try:
        out.write_text(text)
    except OSError as exc:
        raise UserError(f"cannot write: {exc.strerror}", file=str(out)) from None
    print(f"wrote {out}: planner config {export.name} ({export.entry['type']}) for group {group}")
    print(f"put it in your MoveIt config package's config/ompl_planning.yaml: the {export.name} entry under "
          f"planner_configs, {export.name} in {group}'s planner_configs list; then plan with planner_id "
          f"{export.name}")
    return 0


def run_ompl_log(args) -> int:
    folder, logs = export_store(args.run_dir, args.output)
    print(f"wrote {len(logs)} experiment log(s) (one per problem and budget) into {folder}")
    print(f"make a Planner Arena database: python -m ompl.ompl_benchmark_statistics {folder}/*.log -d benchmark.db "
          f"(OMPL's ompl_benchmark_statistics.py), then load benchmark.db at plannerarena.org")
    return 0
