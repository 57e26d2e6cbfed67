"""``hyperplan robot ...``: helpers for robot descriptions."""

from __future__ import annotations

from pathlib import Path

import yaml
from ..errors import UserError
from ..robot.allowed import compute_allowed_pairs
from ..robot.description import load_robot


def register(sub) -> None:
    p = sub.add_parser("robot", help="robot description helpers")
    rsub = p.add_subparsers(dest="robot_command", metavar="ROBOT_COMMAND", required=True)
    a = rsub.add_parser("allowed-collisions",
                        help="compute allowed-collision pairs from random configurations (for robots without an SRDF)")
    a.add_argument("robot", metavar="ROBOT.yaml")
    a.add_argument("--samples", type=int, default=2000)
    a.add_argument("--seed", type=int, default=0)
    a.add_argument("--always-fraction", type=float, default=0.95,
                   help="a pair colliding in at least this fraction of samples is allowed")
    a.add_argument("--include-never", action="store_true",
                   help="also allow pairs that never collided (faster checks, MoveIt's default; riskier)")
    a.add_argument("--out", required=True, help="YAML file to write; name it in the robot's allowed_collisions")
    a.set_defaults(func=run_allowed)


def run_allowed(args) -> int:
    if args.samples < 1:
        raise UserError(f"--samples: expected at least 1, got {args.samples}")
    # the robot file may not list allowed collisions yet: that is why we are here
    desc = load_robot(args.robot, require_allowed=False)
    by_reason = compute_allowed_pairs(desc, args.samples, args.seed, args.always_fraction, args.include_never)
    pairs = [p for reason in ("adjacent", "always", "never") for p in by_reason[reason]]
    doc = {"robot": desc.name, "samples": args.samples, "seed": args.seed,
           "counts": {k: len(v) for k, v in by_reason.items()}, "allowed_collisions": pairs}
    Path(args.out).write_text(yaml.safe_dump(doc, sort_keys=False))
    print(f"{len(pairs)} allowed pairs ({', '.join(f'{k} {len(v)}' for k, v in by_reason.items())}) -> {args.out}")
    return 0
