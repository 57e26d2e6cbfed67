"""``hyperplan status RUN_DIR``: progress, incumbent, counts and failures of a run (read-only)."""

from __future__ import annotations

from ..errors import UserError
from ..storage.summary import format_status, read_status


def register(sub) -> None:
    p = sub.add_parser("status")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a directory holding hyperplan.sqlite")
    p.add_argument("--failures", type=int, default=10, help="how many of the last failures to list (default 10)")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.failures < 0:
        raise UserError(f"--failures: expected 0 or more, got {args.failures}")
    for line in format_status(args.run_dir, read_status(args.run_dir), args.failures):
        print(line)
    return 0
