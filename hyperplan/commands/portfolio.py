"""``hyperplan portfolio RUN_DIR --size N``: greedy portfolio selection, and (``--run``) real races."""

from __future__ import annotations

from pathlib import Path

from ..engines import ENGINES
from ..errors import UserError
from ..experiments.portfolio import (PORTFOLIO_DIR, compare_races, comparison_markdown, select, selection_markdown,
                                     write_outputs)
from ..study.config import load_run


def register(sub) -> None:
    p = sub.add_parser("portfolio")
    p.add_argument("run_dir", metavar="RUN_DIR", help="an optimize output directory")
    p.add_argument("--size", type=int, required=True, help="number of configurations (parallel planners)")
    p.add_argument("--time", "--budget", type=float, default=None,
                   help="select from evaluations at this budget t, seconds (default: the largest evaluated)")
    p.add_argument("--distinct", action="store_true", help="never pick the same configuration twice")
    p.add_argument("--draws", type=int, default=400, help="simulated races per problem (default 400)")
    p.add_argument("--seed", type=int, default=0, help="seed of the simulated races (default 0)")
    p.add_argument("--run", action="store_true",
                   help="race the portfolio (N processes, first solution wins) against its best single "
                        "configuration and report the measured speedup")
    p.add_argument("--races", type=int, default=5, help="races per problem with --run (default 5)")
    p.add_argument("--problems", nargs="+", default=None, metavar="PROBLEM.yaml",
                   help="problems to race on (default: the run's problems)")
    p.add_argument("--engine", choices=list(ENGINES), default=None,
                   help="engine for --run (default: the run's; auto = native when built)")
    p.add_argument("--run-config", default=None, help="the run config (default: RUN_DIR/run.yaml)")
    p.add_argument("--output", "--out", default=None, help="where to write (default: RUN_DIR/portfolio)")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.draws < 10:
        raise UserError(f"--draws: expected at least 10, got {args.draws}")
    if args.races < 1:
        raise UserError(f"--races: expected at least 1, got {args.races}")
    cfg = load_run(args.run_dir, args.run_config, overrides={"engine": args.engine})
    sel = select(cfg, args.run_dir, args.size, budget=args.time, distinct=args.distinct,
                 draws=args.draws, seed=args.seed)
    print(selection_markdown(sel))
    cmp = None
    if args.run:
        problems = [str(Path(p).resolve()) for p in (args.problems or cfg.problems)]
        for p in problems:
            if not Path(p).is_file():
                raise UserError("problem file not found", file=p)
        cmp = compare_races(cfg, sel.members, problems, sel.budget, args.races)
        print(comparison_markdown(cmp))
    files = write_outputs(sel, Path(args.output) if args.output else Path(args.run_dir) / PORTFOLIO_DIR, cmp)
    print(f"written: {files['markdown']}, {files['yaml']}, {files['json']}")
    return 0
