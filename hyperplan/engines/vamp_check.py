"""``collision: vamp``: refuse a run VAMP cannot plan, in one line, before anything is written.

The command or run asks the engine what it offers in a child process
(:func:`~hyperplan.engines.describe.engine_vamp`), so the calling process
loads no engine, then matches every problem's robot and checks its scene
(:mod:`hyperplan.engines.vamp`).
"""

from __future__ import annotations

from typing import Iterable

from ..errors import UserError
from ..problems.problem import load_problem
from .describe import engine_vamp
from .vamp import check_scene, robot_match, vamp_unavailable


def require_vamp(engine: str, problems: Iterable[str], representation: str = "mesh",
                 file: str | None = None) -> None:
    """Refuse, in one line and before anything is written, a ``collision: vamp`` run that cannot run.

    Asks the engine in a child process (so this process loads none), then
    matches every problem's robot and checks its scene.
    """
    resolved, info = engine_vamp(engine)
    why = vamp_unavailable(info, resolved)
    if why:
        raise UserError(why, file=file)
    seen = set()
    for path in problems:
        problem = load_problem(path)
        key = (str(problem.robot.file), tuple(sorted((problem.other_joints or {}).items())))
        if key not in seen:
            seen.add(key)
            try:
                robot_match(problem.robot, problem.other_joints, info["robots"])
            except UserError as exc:
                raise UserError(f"{exc} (problem {path})", file=file) from None
        check_scene(problem.scene, representation, file=file)
