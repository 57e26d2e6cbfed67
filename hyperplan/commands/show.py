"""``hyperplan show PROBLEM.yaml --output view.png``: picture of a problem (offscreen, no display).

With ``--path PATH.yaml`` (written by ``hyperplan plan --path``, or a MoveIt
trajectory) it draws that motion instead: ``.png`` for the end effector's
trace with ghosted poses, ``.gif`` for an animation.
"""

from __future__ import annotations

import sys

from ..errors import UserError
from ..planning.records import shown
from ..problems.check import ProblemChecker
from ..problems.motion import render_motion
from ..problems.problem import load_problem
from ..problems.render import render_problem


def register(sub) -> None:
    p = sub.add_parser("show")
    p.add_argument("problem", metavar="PROBLEM.yaml", help="the problem file to draw")
    p.add_argument("--output", "--out", required=True, help="PNG file to write (or .gif for an animation of --path)")
    p.add_argument("--path", default=None, metavar="PATH.yaml",
                   help="draw this solution path: end-effector trace and ghosted poses (.png) or an animation (.gif)")
    p.add_argument("--poses", type=int, default=5, help="robot poses drawn along --path in a .png (default 5)")
    p.add_argument("--frames", type=int, default=48, help="frames of a .gif (default 48)")
    p.add_argument("--fps", type=int, default=12, help="frames per second of a .gif (default 12)")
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
    if args.path:
        out = render_motion(args.problem, args.path, args.output, width=args.width, height=args.height,
                            elev=args.elev, azim=args.azim, title=args.title, highlight=tuple(args.highlight),
                            poses=args.poses, frames=args.frames, fps=args.fps)
        print(f"wrote {out}")
        return 0
    out = render_problem(args.problem, args.output, width=args.width, height=args.height, elev=args.elev,
                         azim=args.azim, title=args.title,
                         highlight=tuple(args.highlight))
    print(f"wrote {out}")
    # a picture looks fine when links touch by a millimetre: say what plan would refuse
    bad = ProblemChecker().check(load_problem(args.problem))
    if bad:
        print(f"warning: {bad.problem.file}: {bad.field}: {shown(bad.status)}: {bad.reason}", file=sys.stderr)
    return 0
