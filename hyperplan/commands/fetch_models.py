"""``hyperplan fetch-models``: put the benchmark's robot models, and VAMP's headers, into the cache."""

from __future__ import annotations
from ..robot.models import fetch_models, vamp_include_dir


def register(sub) -> None:
    p = sub.add_parser("fetch-models")
    p.add_argument("--force", action="store_true", help="download again even if cached")
    p.set_defaults(func=run)


def run(args) -> int:
    path = fetch_models(force=args.force)
    print(f"robot models in {path}; VAMP's headers in {vamp_include_dir()} (the native engine's build reads them)")
    return 0
