"""``hyperplan robot ...``: helpers for robot descriptions."""

from __future__ import annotations

import os
import time
from pathlib import Path

import yaml
from ..errors import UserError
from ..planning.job import DEFAULT_SEGMENT_FRACTION
from ..robot.allowed import compute_allowed_pairs
from ..robot.check import check_robot, format_check
from ..robot.description import load_robot
from ..robot.render import render_robot
from ..robot.spheres import robot_spheres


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

    c = rsub.add_parser(
        "check", help="check a robot file alone: meshes, joints, segment resolution, home collision; draw it",
        description="Load a robot file as planning would, with no problem or scene, and print where each "
                    "collision mesh resolved, the planned joints with their limits, what the segment "
                    "fraction means in radians for this robot, and whether home is collision-free (if "
                    "not: which links touch and the allowed-collisions command to run). Exit status 1 "
                    "when home is in collision.")
    c.add_argument("robot", metavar="ROBOT.yaml", help="the robot description YAML (docs/robot.md)")
    c.add_argument("--output", "--out", dest="output", default=None, metavar="ROBOT.png",
                   help="also draw the robot at home to this PNG (links in collision in red)")
    c.add_argument("--segment-fraction", type=float, default=DEFAULT_SEGMENT_FRACTION,
                   help=f"the run config's segment_fraction to explain (default {DEFAULT_SEGMENT_FRACTION:g})")
    c.set_defaults(func=run_check)

    s = rsub.add_parser(
        "spheres", help="fit and cache robots' sphere models now (collision: spheres, VAMP's self check)",
        description="Fit the sphere model of each robot file (docs/spheres.md) and cache it, so the first "
                    "run with collision: spheres or vamp does not spend a minute or so per robot fitting it "
                    "(setup.sh runs this for the shipped robots). A model already cached is read, not refitted.")
    s.add_argument("robots", nargs="+", metavar="ROBOT.yaml", help="robot description YAML files (docs/robot.md)")
    s.set_defaults(func=run_spheres)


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


def run_check(args) -> int:
    if not args.segment_fraction > 0:
        raise UserError(f"--segment-fraction: expected a positive fraction, got {args.segment_fraction:g}")
    # a robot being set up may not have its allowed pairs yet: report that instead of refusing
    desc = load_robot(args.robot, require_allowed=False)
    result = check_robot(desc)
    for line in format_check(result, args.segment_fraction):
        print(line)
    if args.output:
        touching = {link for pair in result.home_contacts for link in pair}
        print(f"wrote {render_robot(desc, args.output, touching=touching)}")
    return 1 if result.home_contacts else 0


def run_spheres(args) -> int:
    for path in args.robots:
        desc = load_robot(path)
        t0 = time.perf_counter()
        model = robot_spheres(desc)
        count = sum(len(s.radii) for s in model.links)
        print(f"{path}: {desc.name}, {count} spheres on {len(model.links)} links ({model.source}), "
              f"{time.perf_counter() - t0:.1f} s")
    return 0
