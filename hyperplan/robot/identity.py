"""Which physical robot a robot file plans for.

Two robot files can describe one robot: Baxter's ``baxter_left.yaml`` and
``baxter_right.yaml`` plan for its two arms. A robot file's optional
``identity`` field names the physical robot (``identity: baxter`` in both);
without it the robot is its ``name``. "The same robot" (e.g. the problems
``evaluate --across-classes`` collects) means the same identity.

Read from the robot file's YAML alone (no URDF, no meshes), so that scanning
hundreds of problem files stays cheap.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from ..errors import UserError
from ..yamlio import Fields, load_yaml


@lru_cache(maxsize=256)
def _identity(path: str, mtime: float) -> str:
    f = Fields(load_yaml(path), path)
    if f.has("identity"):
        return f.str("identity")
    if f.has("name"):
        return f.str("name")
    raise f.error("name", "missing: a robot file names its robot")


def robot_identity(robot_file: str | Path) -> str:
    """The physical robot of a robot file: its ``identity``, else its ``name``."""
    path = Path(robot_file).resolve()
    try:
        mtime = path.stat().st_mtime
    except OSError:
        raise UserError("robot file not found", file=str(path)) from None
    return _identity(str(path), mtime)
