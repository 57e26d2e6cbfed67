"""``hyperplan evaluate RUN_DIR``: Table I (optimized vs baseline, octomap, generalization)."""

from __future__ import annotations

from pathlib import Path

from ..engines import ENGINES
from ..engines.describe import engine_registry
from ..errors import UserError
from ..experiments.evaluate import EVAL_DIR, evaluate
from ..experiments.tables import NA_THRESHOLD, print_summary, write_tables
from ..planning.job import COLLISION_MODELS, DEFAULT_OCTOMAP_RESOLUTION
from ..study.baseline import default_baseline
from ..study.best_config import best_of_run, read_planner_config
from ..study.config import load_run
from .plan import parse_params


def register(sub) -> None:
    p = sub.add_parser("evaluate")
    p.add_argument("run_dir", metavar="RUN_DIR", nargs="?",
                   help="an optimize output directory (with run.yaml and best.yaml)")
    p.add_argument("--config", metavar="BEST.yaml", default=None,
                   help="the planner configuration to evaluate (default: the run's best.yaml)")
    p.add_argument("--run-config", metavar="CONFIG.yaml", default=None,
                   help="the run config (problems, loss, engine); default: RUN_DIR/run.yaml")
    p.add_argument("--time", "--budget", type=float, default=None,
                   help="the test budget: t in seconds per problem for every job of the table, optimized "
                        "and baseline alike (default: the run config's test_budget, else its max "
                        "budget; the paper's grid, configs/paper: 120 for L_q/D_q, 300 for C_q)")
    p.add_argument("--baseline", metavar="PLANNER", default=None,
                   help="the baseline planner (default per loss: RRTConnect for L_q and D_q, as in the "
                        "paper; RRTstar for C_q, the paper's natural choice for convergence)")
    p.add_argument("--baseline-param", action="append", default=[], metavar="NAME=VALUE",
                   help="a parameter of the baseline planner, repeatable (default: OMPL's defaults)")
    p.add_argument("--within-class", action="store_true",
                   help="also the other problem files in the training problems' folders")
    p.add_argument("--across-classes", action="store_true",
                   help="also every other problem of the same robot under --generated-root")
    p.add_argument("--across-per-class", type=int, default=None, metavar="N",
                   help="across classes: only the first N problems of each class folder (default: all)")
    p.add_argument("--generated-root", default=None,
                   help="where --across-classes looks for problems (default: scenes/generated)")
    p.add_argument("--no-octomap", action="store_true", help="skip the octomap columns")
    p.add_argument("--resolution", type=float, default=None,
                   help="octomap resolution in metres (default: the run's octomap_resolution, "
                        f"{DEFAULT_OCTOMAP_RESOLUTION:g})")
    p.add_argument("--na-threshold", type=float, default=NA_THRESHOLD,
                   help=f"losses above this print as N/A (default {NA_THRESHOLD:g}, as in the paper)")
    p.add_argument("--label", default=None, help="the table row's problem class (default: from the "
                                                 "training problems' folder, else the run's name)")
    p.add_argument("--engine", choices=list(ENGINES), default=None,
                   help="planning engine (default: the run's; auto = native when built)")
    p.add_argument("--collision", choices=list(COLLISION_MODELS), default=None,
                   help="the robot's collision model in every column, octomap ones too (default: the run's)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: the run's)")
    p.add_argument("--output", "--out", default=None,
                   help="where the store and tables go (default: RUN_DIR/evaluate)")
    p.add_argument("--force-new", action="store_true", help="start the evaluation store over")
    p.set_defaults(func=run)


def baseline_config(cfg, planner: str | None, params: list[str]) -> dict:
    """The baseline as a flat configuration, checked against the engine's registry."""
    if planner is None:
        if params:
            raise UserError("--baseline-param needs --baseline PLANNER")
        return default_baseline(cfg.loss.name)
    values = parse_params(params) if params else {}
    try:
        parsed = engine_registry(cfg.engine).get(planner).parse_params(values)
    except UserError as exc:
        raise UserError(f"--baseline: {exc}") from None
    return {"planner": planner, **parsed}


def run(args) -> int:
    if args.run_dir is None and (args.config is None or args.run_config is None):
        raise UserError("give RUN_DIR, or --config BEST.yaml with --run-config CONFIG.yaml")
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers: expected at least 1, got {args.workers}")
    if args.resolution is not None and not args.resolution > 0:
        raise UserError(f"--resolution: expected a positive size in metres, got {args.resolution}")
    cfg = load_run(args.run_dir, args.run_config, overrides={
        "workers": args.workers, "engine": args.engine, "octomap_resolution": args.resolution,
        "collision": args.collision})
    if args.config:
        planner, params = read_planner_config(args.config)
        config = {"planner": planner, **params}
    else:
        config = best_of_run(args.run_dir)
    if args.across_per_class is not None and args.across_per_class < 1:
        raise UserError(f"--across-per-class: expected at least 1, got {args.across_per_class}")
    baseline = baseline_config(cfg, args.baseline, args.baseline_param)
    out = Path(args.output) if args.output else Path(cfg.output) / EVAL_DIR
    ev = evaluate(cfg, config, budget=args.time, within_class=args.within_class, baseline=baseline,
                  across_classes=args.across_classes, generated_root=args.generated_root,
                  across_per_class=args.across_per_class,
                  octomap=not args.no_octomap, store_dir=out, na_threshold=args.na_threshold,
                  label=args.label, force_new=args.force_new)
    files = write_tables([ev], out)
    print_summary(ev)
    print(f"written: {files['markdown']}, {files['csv']}, {files['json']}")
    return 0
