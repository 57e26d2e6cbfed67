"""MoveIt's YAML: PlanningScene (obstacles) and MotionPlanRequest (start, goal).

These are the formats of MotionBenchMaker's published problems: a scene's
``world.collision_objects[]`` each with ``primitives`` (box [x, y, z],
cylinder [height, radius], sphere [radius]) and ``primitive_poses``, and
optionally ``meshes``/``mesh_poses`` and an object ``pose`` that the others
are relative to; a request's ``start_state.joint_state`` and
``goal_constraints[0].joint_constraints``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UserError
from ..geometry import Shape, pose_matrix
from ..robot.collision import Obstacle
from ..yamlio import Fields, load_yaml

# shape_msgs/SolidPrimitive type ids, for files that write numbers
_PRIMITIVE_IDS = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}


def _pose(raw, file: Path, field: str) -> np.ndarray:
    f = Fields(raw, file, field)
    pos = f.get("position", [0, 0, 0])
    ori = f.get("orientation", [0, 0, 0, 1])
    if isinstance(pos, dict):
        pos = [pos.get(k, 0.0) for k in "xyz"]
    if isinstance(ori, dict):
        ori = [ori.get(k, 0.0) for k in "xyzw"]
    try:
        return pose_matrix(pos, ori)
    except (ValueError, TypeError) as exc:
        raise UserError(f"bad pose: {exc}", file=str(file), field=field) from None


def _primitive(raw, file: Path, field: str) -> Shape:
    f = Fields(raw, file, field)
    kind = f.require("type")
    if isinstance(kind, int):
        kind = _PRIMITIVE_IDS.get(kind, str(kind))
    kind = str(kind).lower()
    dims = f.floats("dimensions")
    need = {"box": 3, "sphere": 1, "cylinder": 2}
    if kind not in need:
        raise f.error("type", f"{kind!r} is not supported; expected box, sphere or cylinder")
    if len(dims) != need[kind] or min(dims) <= 0:
        raise f.error("dimensions", f"a {kind} needs {need[kind]} positive numbers, got {dims}")
    if kind == "cylinder":
        height, radius = dims
        return Shape("cylinder", (radius, height))
    return Shape(kind, tuple(dims))


def _mesh(raw, file: Path, field: str) -> Shape:
    f = Fields(raw, file, field)
    verts = np.asarray([[v.get("x", 0), v.get("y", 0), v.get("z", 0)] if isinstance(v, dict) else v
                        for v in f.require("vertices")], dtype=float)
    tris = np.asarray([t.get("vertex_indices") if isinstance(t, dict) else t
                       for t in f.require("triangles")], dtype=np.int32)
    if verts.ndim != 2 or verts.shape[1] != 3 or tris.ndim != 2 or tris.shape[1] != 3:
        raise UserError("mesh needs vertices [x, y, z] and triangles of 3 indices", file=str(file), field=field)
    return Shape("mesh", (), verts, tris, f"{file}:{field}")


def planning_scene_obstacles(data: dict, path: Path) -> list[Obstacle]:
    """The obstacles of a MoveIt PlanningScene mapping (its ``world.collision_objects``)."""
    world = Fields(data, path).sub("world")
    objects = world.get("collision_objects") or []
    obstacles = []
    for i, raw in enumerate(objects):
        field = f"world.collision_objects[{i}]"
        of = Fields(raw, path, field)
        if of.get("operation", 0) not in (0, "ADD", "add"):
            continue
        frame = (of.get("header") or {}).get("frame_id", "")
        name = of.str("id", default=f"object{i}")
        object_pose = _pose(of.get("pose"), path, f"{field}.pose") if of.has("pose") else np.eye(4)
        prims = of.get("primitives") or []
        prim_poses = of.get("primitive_poses") or []
        if len(prims) != len(prim_poses):
            raise of.error("primitive_poses", f"{len(prims)} primitives but {len(prim_poses)} poses")
        for k, (p, pp) in enumerate(zip(prims, prim_poses)):
            shape = _primitive(p, path, f"{field}.primitives[{k}]")
            pose = object_pose @ _pose(pp, path, f"{field}.primitive_poses[{k}]")
            obstacles.append(Obstacle(name if len(prims) == 1 else f"{name}/{k}", shape, pose))
        meshes = of.get("meshes") or []
        mesh_poses = of.get("mesh_poses") or []
        if len(meshes) != len(mesh_poses):
            raise of.error("mesh_poses", f"{len(meshes)} meshes but {len(mesh_poses)} poses")
        for k, (m, mp) in enumerate(zip(meshes, mesh_poses)):
            shape = _mesh(m, path, f"{field}.meshes[{k}]")
            obstacles.append(Obstacle(f"{name}/mesh{k}", shape,
                                      object_pose @ _pose(mp, path, f"{field}.mesh_poses[{k}]")))
        del frame  # MBM writes base_link; frames other than the robot base are not resolved
    return obstacles


def read_request(path: str | Path) -> dict:
    """Start and goal joint values and the group of a MotionPlanRequest file.

    Returns ``{"group": str|None, "start": {joint: value}, "goal": {joint: value}}``.
    """
    path = Path(path)
    f = Fields(load_yaml(path), path)
    start = {}
    if f.has("start_state"):
        js = f.sub("start_state").sub("joint_state", default={})
        names = js.strings("name", default=[]) or []
        values = js.floats("position", default=[]) or []
        if len(names) != len(values):
            raise js.error("position", f"{len(names)} names but {len(values)} positions")
        start = dict(zip(names, values))
    goals = f.get("goal_constraints") or []
    if not isinstance(goals, list) or not goals:
        raise f.error("goal_constraints", "missing: expected a list with joint_constraints")
    if len(goals) > 1:
        raise f.error("goal_constraints", f"{len(goals)} goals; only one joint-space goal is supported")
    gf = Fields(goals[0], path, "goal_constraints[0]")
    jc = gf.get("joint_constraints") or []
    if not jc:
        raise gf.error("joint_constraints", "missing: only joint-space goals are supported")
    goal = {}
    for k, c in enumerate(jc):
        cf = Fields(c, path, f"goal_constraints[0].joint_constraints[{k}]")
        goal[cf.str("joint_name")] = float(cf.number("position"))
    return {"group": f.get("group_name"), "start": start, "goal": goal}
