"""Which problem files belong together: same robot, same folder (a class), or under one root.

"Same robot" means the same physical robot (:mod:`hyperplan.robot.identity`):
Baxter's two arm files are one robot.
"""

from __future__ import annotations

import functools
from pathlib import Path

import yaml

from ..errors import UserError
from ..robot.identity import robot_identity
from ..study.config import CONFIGS_DIR, RunConfig
from ..yamlio import parse_yaml

#: where ``--across-classes`` looks by default
DEFAULT_GENERATED_ROOT = CONFIGS_DIR.parent / "scenes" / "generated"


def problem_header(path: Path) -> dict | None:
    """The YAML mapping of a problem file, or None when the file is something else."""
    try:
        data = parse_yaml(path.read_text())
    except (OSError, yaml.YAMLError, UnicodeDecodeError, UserError):
        return None
    if not isinstance(data, dict) or "robot" not in data:
        return None
    if "request" in data or ("scene" in data and "start" in data and "goal" in data):
        return data
    return None


def problem_robot(path: str | Path) -> str | None:
    """The resolved robot file of a problem file, or None when it is no problem file."""
    path = Path(path)
    data = problem_header(path)
    if data is None or not isinstance(data.get("robot"), str):
        return None
    robot = Path(data["robot"])
    return str((robot if robot.is_absolute() else path.parent / robot).resolve())


def problem_robot_identity(path: str | Path) -> str | None:
    """The physical robot a problem file plans for, or None when it is no problem file."""
    path = Path(path).resolve()
    try:
        mtime = path.stat().st_mtime_ns
    except OSError:
        return None
    return _problem_robot_identity(str(path), mtime)


@functools.lru_cache(maxsize=8192)
def _problem_robot_identity(path: str, mtime: int) -> str | None:
    # cached: a grid scans the same few hundred files for every row
    robot = problem_robot(path)
    return None if robot is None else robot_identity(robot)


def _robots(cfg: RunConfig) -> set[str]:
    robots = {problem_robot_identity(p) for p in cfg.problems}
    robots.discard(None)
    return robots


def within_class_problems(cfg: RunConfig) -> list[str]:
    """The other problem files (same robot) in the folders of the training problems."""
    training = {str(Path(p).resolve()) for p in cfg.problems}
    robots = _robots(cfg)
    out: list[str] = []
    for folder in dict.fromkeys(Path(p).resolve().parent for p in cfg.problems):
        for f in sorted(folder.glob("*.yaml")):
            s = str(f.resolve())
            if s not in training and s not in out and problem_robot_identity(f) in robots:
                out.append(s)
    return out


def across_class_problems(cfg: RunConfig, root: str | Path | None = None) -> list[str]:
    """Every problem file of the same robot under ``root`` (recursively), training problems excluded."""
    root = Path(root) if root is not None else DEFAULT_GENERATED_ROOT
    if not root.is_dir():
        raise UserError("--across-classes: no such folder of problems (set it with --generated-root)",
                        file=str(root))
    training = {str(Path(p).resolve()) for p in cfg.problems}
    robots = _robots(cfg)
    out = []
    for f in sorted(root.rglob("*.yaml")):
        s = str(f.resolve())
        if s not in training and problem_robot_identity(f) in robots:
            out.append(s)
    return out


def first_per_class(paths: list[str], n: int) -> list[str]:
    """The first ``n`` problems (in file order) of each class folder: a sample of a generated set,
    whose instances are independent draws, so the first ``n`` are as random as any ``n``."""
    kept: dict[Path, int] = {}
    out = []
    for p in paths:
        folder = Path(p).parent
        if kept.get(folder, 0) < n:
            kept[folder] = kept.get(folder, 0) + 1
            out.append(p)
    return out
