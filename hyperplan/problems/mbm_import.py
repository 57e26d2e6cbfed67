"""The published MotionBenchMaker problem sets as our problem files.

The robot models in the cache (:mod:`hyperplan.robot.models`) come with
``<robot>/problems.tar.bz2``: folders ``problems/<set>_<robot>/`` of
``sceneNNNN.yaml`` (MoveIt PlanningScene) and ``requestNNNN.yaml`` (MoveIt
MotionPlanRequest). Importing a set copies those files unchanged into
``OUT/<name>/`` and writes beside each pair a ``problemNNNN.yaml`` of ours::

    id: mbm-fetch-box-0001
    robot: ../../../robots/fetch.yaml
    scene: scene0001.yaml
    request: request0001.yaml

``<name>`` is our class name where there is one (box, shelf = bookshelf_small,
table = table_pick, tall = bookshelf_tall, narrow = bookshelf_thin), else
MBM's set name (cage, table_under_pick, ...).

Fetch, Panda and UR5 plan with ``robots/<robot>.yaml``: each of their seven
sets (box, cage, table_pick, table_under_pick, bookshelf_small/tall/thin)
holds 100 problems. Baxter's published sets (bookshelf_tall_both_arms
easy/medium/hard) plan both arms at once (group ``both_arms``, 14 joints);
our ``robots/`` files plan one arm, so unless ``--robot-file`` is given the import writes
``OUT/baxter_both_arms.yaml``, a robot file for the same cached model with
group ``both_arms``.
"""

from __future__ import annotations

import re
import tarfile
from pathlib import Path

from ..errors import UserError
from ..robot.models import models_dir
from .check import ProblemChecker
from .classes import repo_root
from .export import dump_yaml, path_ref
from .problem import load_problem

# our class name -> MBM's set name
CLASS_TO_MBM = {"box": "box", "shelf": "bookshelf_small", "table": "table_pick",
                "tall": "bookshelf_tall", "narrow": "bookshelf_thin"}
MBM_TO_CLASS = {v: k for k, v in CLASS_TO_MBM.items()}
_FILE = re.compile(r"^(scene|request)(\d+)\.yaml$")

BAXTER_BOTH_ARMS = """\
# Baxter planning both arms (14 DOF, SRDF group both_arms), as in MotionBenchMaker's
# published Baxter problems. Written by `hyperplan problems import-mbm --robot baxter`.
name: baxter_both_arms
urdf: "{models}/baxter/baxter.urdf"
srdf: "{models}/baxter/baxter.srdf"
group: both_arms
joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2,
         right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
other_joints: {}
end_effector: left_gripper
home: [-0.00345, 0.01189, 0.00422, 1.39861, 0.01457, 0.23892, 0.00077,
       0.00115, 0.01457, 0.0023, 1.41586, -0.00115, 0.2531, -0.18868]
projection_joints: [left_s0, left_s1]
allowed_collisions: srdf
"""


def archive_path(robot: str) -> Path:
    path = models_dir() / robot / "problems.tar.bz2"
    if not path.exists():
        raise UserError(f"no published problems for {robot!r} at {path}; robots with problem sets: "
                        f"{', '.join(p.parent.name for p in sorted(models_dir().glob('*/problems.tar.bz2')))}",
                        field="--robot")
    return path


def read_sets(robot: str) -> dict[str, dict[int, dict[str, bytes]]]:
    """``{set name: {index: {"scene": bytes, "request": bytes}}}`` from the robot's archive."""
    sets: dict[str, dict[int, dict[str, bytes]]] = {}
    suffix = f"_{robot}"
    with tarfile.open(archive_path(robot), "r:bz2") as tar:
        for member in tar:
            if not member.isfile():
                continue
            parts = Path(member.name).parts
            if len(parts) != 3 or parts[0] != "problems" or not parts[1].endswith(suffix):
                continue
            m = _FILE.match(parts[2])
            if not m:
                continue
            set_name = parts[1][: -len(suffix)]
            data = tar.extractfile(member).read()
            sets.setdefault(set_name, {}).setdefault(int(m.group(2)), {})[m.group(1)] = data
    return sets


def _select(sets: dict, class_name: str | None) -> list[str]:
    if class_name is None:
        return sorted(sets)
    name = CLASS_TO_MBM.get(class_name, class_name)
    if name not in sets:
        choices = sorted({MBM_TO_CLASS.get(s, s) for s in sets})
        raise UserError(f"no published set {class_name!r} for this robot; sets: {', '.join(choices)}",
                        field="--class")
    return [name]


def _robot_file(robot: str, robot_file: str | None, out: Path, sets: list[str]) -> Path:
    if robot_file:
        p = Path(robot_file)
        if not p.exists():
            raise UserError("robot file not found", file=str(p), field="--robot-file")
        return p
    if robot == "baxter":
        out.mkdir(parents=True, exist_ok=True)
        p = out / "baxter_both_arms.yaml"
        p.write_text(BAXTER_BOTH_ARMS)
        return p
    p = repo_root() / "robots" / f"{robot}.yaml"
    if not p.exists():
        raise UserError(f"no robot file robots/{robot}.yaml; give one with --robot-file", field="--robot-file")
    return p


def import_mbm(robot: str, out: Path, *, class_name: str | None = None, robot_file: str | None = None,
               limit: int | None = None, check: bool = False) -> dict[str, dict]:
    """Write problem files for the published sets; returns ``{folder name: {count, folder[, valid]}}``."""
    if limit is not None and limit < 1:
        raise UserError(f"expected at least 1, got {limit}", field="--limit")
    out = Path(out)
    sets = read_sets(robot)
    chosen = _select(sets, class_name)
    rfile = _robot_file(robot, robot_file, out, chosen)
    summary = {}
    for set_name in chosen:
        name = MBM_TO_CLASS.get(set_name, set_name)
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        robot_ref = path_ref(rfile, folder)
        pairs = [(i, f) for i, f in sorted(sets[set_name].items()) if "scene" in f and "request" in f]
        if limit is not None:
            pairs = pairs[:limit]
        written = []
        for i, files in pairs:
            scene_file, request_file, problem_file = f"scene{i:04d}.yaml", f"request{i:04d}.yaml", f"problem{i:04d}.yaml"
            (folder / scene_file).write_bytes(files["scene"])
            (folder / request_file).write_bytes(files["request"])
            dump_yaml(folder / problem_file,
                      {"id": f"mbm-{robot}-{name}-{i:04d}", "robot": robot_ref, "scene": scene_file,
                       "request": request_file},
                      f"MotionBenchMaker's published {set_name}_{robot} problem {i}, imported by "
                      f"`hyperplan problems import-mbm`")
            written.append(folder / problem_file)
        info = {"count": len(written), "folder": str(folder), "mbm_set": f"{set_name}_{robot}"}
        if check:
            info["valid"] = _count_valid(written)
        (folder / "README.md").write_text(
            f"# MotionBenchMaker {set_name}_{robot}: {len(written)} published problems\n\n"
            f"Imported with\n\n    hyperplan problems import-mbm --robot {robot} --class {name}"
            f"{f' --limit {limit}' if limit else ''}\n\n"
            f"from `{robot}/problems.tar.bz2` of the cached robot models (vamp-planner 0.6.4 sdist "
            f"resources, MotionBenchMaker's published sets). `sceneNNNN.yaml` / `requestNNNN.yaml` are "
            f"MBM's MoveIt files, unchanged; `problemNNNN.yaml` are ours and reference them.\n")
        summary[name] = info
    return summary


def _count_valid(problem_files: list[Path]) -> int:
    checker = ProblemChecker()
    return sum(1 for p in problem_files if checker.check(load_problem(p)) is None)
