"""``hyperplan planners``: an engine's planners, their parameters and projections."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("planners")
    p.set_defaults(func=run)


def run(args) -> int:
    return 0
