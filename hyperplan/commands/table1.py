"""``hyperplan table1 GRID_DIR``: every Table I row (optimize + evaluate), one merged table, resumable."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

from ..experiments.table1 import GridSettings, check_collision, load_grid, run_grid, select_rows, write_merged
from ..experiments.table1_estimate import print_estimate
from ..planning.job import COLLISION_MODELS


def register(sub) -> None:
    p = sub.add_parser("table1")
    p.add_argument("grid", metavar="GRID_DIR",
                   help="a folder with published.yaml and one run config per row (configs/paper)")
    p.add_argument("--rows", nargs="+", default=None, metavar="KEY",
                   help="only these rows (keys or globs, e.g. fetch-L_q-box 'baxter-*-shelf'); default: all")
    p.add_argument("--scale", type=float, default=1.0,
                   help="multiply every budget (training max/min and the test budget) by this factor "
                        "(default 1: the paper's budgets); the tables say so")
    p.add_argument("--iterations", type=int, default=None,
                   help="Hyperband iterations instead of the configs' (min budget = max / 3^N): fewer "
                        "budgets and jobs; a departure from the paper's schedule, the tables say so")
    p.add_argument("--across-per-class", type=int, default=None, metavar="N",
                   help="across classes: only the first N problems of each class (default: all)")
    p.add_argument("--no-octomap", action="store_true", help="skip the octomap columns")
    p.add_argument("--collision", default="mesh", choices=list(COLLISION_MODELS),
                   help="the robot's collision model of every row: mesh (exact, the paper's), spheres or vamp "
                        "(native engine; docs/vamp.md); default output runs/table1/scale-S-<model>")
    p.add_argument("--output", "--out", default=None,
                   help="where rows and the merged table go (default: runs/table1/scale-S)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: the configs')")
    p.add_argument("--seed", type=int, default=0,
                   help="shift every row's optimizer seed by this much (each row's seed is derived from its "
                        "key, so rows start apart; default 0)")
    p.add_argument("--dask-scheduler", default=None, metavar="ADDRESS",
                   help="plan every job on this Dask scheduler's workers, e.g. tcp://host:8786")
    p.add_argument("--estimate", action="store_true",
                   help="only print the grid's planning budget and job counts, and the wall time this "
                        "implies for --workers (see --job-overhead and --row-overhead); runs nothing")
    p.add_argument("--job-overhead", type=float, default=None, metavar="SECONDS",
                   help="with --estimate: wall seconds a job costs beyond its planning budget "
                        "(default: measured from the finished rows under --output, else 0.5)")
    p.add_argument("--row-overhead", type=float, default=None, metavar="SECONDS",
                   help="with --estimate: wall seconds a row costs besides its jobs (engine, worker "
                        "start-up, problem scans; default: measured, else 60)")
    p.set_defaults(func=run)


def run(args) -> int:
    grid_rows = load_grid(args.grid)
    rows = select_rows(grid_rows, args.rows)
    model = "" if args.collision == "mesh" else f"-{args.collision}"
    out = Path(args.output) if args.output else Path("runs") / "table1" / f"scale-{args.scale:g}{model}"
    s = GridSettings(out=out, scale=args.scale, iterations=args.iterations,
                     across_per_class=args.across_per_class, workers=args.workers,
                     dask_scheduler=args.dask_scheduler, octomap=not args.no_octomap, seed=args.seed,
                     collision=args.collision)
    if args.estimate:
        print_estimate(rows, s, args.job_overhead, args.row_overhead)
        return 0
    check_collision(rows, s)
    if s.scale != 1:
        print(f"SCALED RUN: every budget is the paper's times {s.scale:g} (training and test)")
    if s.iterations is not None:
        print(f"schedule changed: {s.iterations} Hyperband iterations instead of the configs'")
    command = "hyperplan " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:2] == ["table1"] else ""
    grid = run_grid(grid_rows, s, selected=rows, command=command)
    files = write_merged(grid)
    print(files["markdown"].read_text())
    print(f"written: {files['markdown']}, {files['csv']}")
    return 0
