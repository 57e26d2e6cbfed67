"""``hyperplan robot ...``: helpers for robot descriptions."""

from __future__ import annotations

import os
from pathlib import Path

import yaml
from ..errors import UserError
from ..robot.allowed import compute_allowed_pairs
from ..robot.description import load_robot


def register(sub) -> None:
    p = sub.add_parser("robot")
    rsub = p.add_subparsers(dest="robot_command", metavar="ROBOT_COMMAND", required=True)
    a = rsub.add_parser(
        "allowed-collisions",
        help="compute allowed-collision pairs from random configurations (for robots without an SRDF)",
        description="Compute the link pairs collision checking may skip, for a robot without an SRDF. Steps: "
                    "(1) write the robot YAML (allowed_collisions may be left out, or already name the file "
                    "step 2 writes); (2) run this command with --output, e.g. --output allowed.yaml beside the robot "
                    "YAML; (3) put allowed_collisions: allowed.yaml in the robot YAML (relative to it). "
                    "A robot with an SRDF needs none of this: allowed_collisions: srdf.")
    a.add_argument("robot", metavar="ROBOT.yaml", help="the robot description YAML (docs/robot.md)")
    a.add_argument("--samples", type=int, default=2000,
                   help="random joint configurations to check every link pair in (default 2000)")
    a.add_argument("--seed", type=int, default=0, help="seed of the random configurations (default 0)")
    a.add_argument("--always-fraction", type=float, default=0.95,
                   help="a pair colliding in at least this fraction of samples is allowed")
    a.add_argument("--include-never", action="store_true",
                   help="also allow pairs that never collided (faster checks, MoveIt's default; riskier)")
    a.add_argument("--output", "--out", required=True,
                   help="YAML file to write (then name it in the robot YAML's allowed_collisions)")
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
    Path(args.output).write_text(yaml.safe_dump(doc, sort_keys=False))
    print(f"{len(pairs)} allowed pairs ({', '.join(f'{k} {len(v)}' for k, v in by_reason.items())}) -> {args.output}")
    rel = os.path.relpath(Path(args.output).resolve(), Path(args.robot).resolve().parent)
    print(f"next: put allowed_collisions: {rel} in {args.robot}")
    return 0
