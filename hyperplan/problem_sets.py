"""Which problem files belong together: same robot, same folder (a class), or under one root."""

from __future__ import annotations

from pathlib import Path

import yaml

from .config import CONFIGS_DIR, RunConfig
from .errors import UserError
from .yamlio import parse_yaml

#: where ``--across-classes`` looks by default
DEFAULT_GENERATED_ROOT = CONFIGS_DIR.parent / "scenes" / "generated"


def _problem_header(path: Path) -> dict | None:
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
    data = _problem_header(path)
    if data is None or not isinstance(data.get("robot"), str):
        return None
    robot = Path(data["robot"])
    return str((robot if robot.is_absolute() else path.parent / robot).resolve())


def _robots(cfg: RunConfig) -> set[str]:
    robots = {problem_robot(p) for p in cfg.problems}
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
            if s not in training and s not in out and problem_robot(f) in robots:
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
        if s not in training and problem_robot(f) in robots:
            out.append(s)
    return out
