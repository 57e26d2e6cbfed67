"""The command line and problem listing that the MotionBenchMaker planning benchmarks share.

MBM_DIR holds the sets ``hyperplan problems import-mbm --robot fetch --output
MBM_DIR`` wrote, one folder per set; a benchmark plans every ``--every``-th
problem of each.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser, every: int) -> None:
    parser.add_argument("mbm_dir")
    parser.add_argument("--every", type=int, default=every)
    parser.add_argument("--time", type=float, default=10.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sets", default=None, help="comma-separated set folders (default: all)")


def problem_sets(args: argparse.Namespace) -> list[tuple[str, list[Path]]]:
    """(set name, its every ``--every``-th problem file) for each chosen set, in name order."""
    root = Path(args.mbm_dir)
    sets = args.sets.split(",") if args.sets else sorted(p.name for p in root.iterdir() if p.is_dir())
    return [(name, sorted((root / name).glob("problem*.yaml"))[:: args.every]) for name in sets]


def solve_time(record, limit: float) -> float:
    """A run's solve time, the time limit for an unsolved one (as the medians count it)."""
    return record.time if record.status == "exact" else limit
