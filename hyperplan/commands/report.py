"""``hyperplan report RUN_DIR``: Fig. 2, the incumbent over time, a Markdown/HTML report."""

from __future__ import annotations
from ..errors import UserError
from ..experiments.report import write_report


def register(sub) -> None:
    p = sub.add_parser("report")
    p.add_argument("run_dir", metavar="RUN_DIR", help="an optimize output directory")
    p.add_argument("--output", "--out", default=None, help="where to write (default: RUN_DIR/report)")
    p.add_argument("--top", type=int, default=7,
                   help="planners with their own colour, by samples; the rest are grey (default 7)")
    p.add_argument("--title", default=None, help="title of the plots and the report (default: run name)")
    p.set_defaults(func=run)


def run(args) -> int:
    from pathlib import Path

    if args.top < 1:
        raise UserError(f"--top: expected at least 1, got {args.top}")
    if not Path(args.run_dir).is_dir():
        raise UserError("no such run directory", file=args.run_dir)
    files = write_report(args.run_dir, args.output, top=args.top, title=args.title)
    for kind, path in files.items():
        print(f"{kind}: {path}")
    return 0
