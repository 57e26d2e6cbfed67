"""``hyperplan show PROBLEM.yaml --out view.png``: picture of a problem (offscreen, no display)."""

from __future__ import annotations
from ..errors import UserError
from ..problems.render import render_problem


def register(sub) -> None:
    p = sub.add_parser("show", help="render a problem's scene with the robot at start and goal to a PNG")
    p.add_argument("problem", metavar="PROBLEM.yaml")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--width", type=int, default=800, help="pixels (default 800)")
    p.add_argument("--height", type=int, default=600, help="pixels (default 600)")
    p.add_argument("--elev", type=float, default=22.0, help="camera elevation in degrees (default 22)")
    p.add_argument("--azim", type=float, default=None,
                   help="camera azimuth in degrees (default: from behind the robot, towards the scene)")
    p.add_argument("--title", default=None, help="title (default: problem id and robot)")
    p.add_argument("--highlight", action="append", default=[], metavar="OBJECT",
                   help="draw this scene object in red (repeatable), e.g. the grasp target")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.width < 50 or args.height < 50:
        raise UserError(f"image too small: {args.width}x{args.height}", field="--width/--height")
    out = render_problem(args.problem, args.out, width=args.width, height=args.height, elev=args.elev,
                         azim=args.azim, title=args.title,
                         highlight=tuple(args.highlight))
    print(f"wrote {out}")
    return 0
