"""Writing problems: our problem/scene YAML, and MoveIt's PlanningScene / MotionPlanRequest.

The MoveIt files are what MotionBenchMaker publishes (and what
:mod:`hyperplan.scene.moveit` reads): objects in the robot's root frame,
cylinders as ``[height, radius]``, one joint-space goal.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import yaml

from ..geometry import Shape
from ..robot.description import RobotDescription
from ..scene.scene import Scene
from .classes import pose_to_dict, rounded


def _flow(value) -> str:
    """One value as flow YAML on one line (scalars too: dumped inside a list, brackets cut)."""
    return yaml.safe_dump([value], default_flow_style=True, width=100000, sort_keys=False).strip()[1:-1]


def dump_yaml(path: Path, data: dict, header: str = "") -> None:
    """Write a mapping as YAML with a comment header, keys in insertion order.

    Nested mappings are written one entry per line (a problem's joint
    values), lists of mappings one flow item per line (a scene's objects),
    everything below that in flow style.
    """
    lines = [f"# {line}" if line else "#" for line in header.splitlines()] if header else []
    for key, value in data.items():
        if isinstance(value, dict) and value:
            lines.append(f"{_flow(key)}:")
            lines += [f"  {_flow(k)}: {_flow(v)}" for k, v in value.items()]
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            lines.append(f"{_flow(key)}:")
            lines += [f"  - {_flow(v)}" for v in value]
        else:
            lines.append(f"{_flow(key)}: {_flow(value)}")
    path.write_text("\n".join(lines) + "\n")


def path_ref(target: Path, from_dir: Path) -> str:
    """``target`` as written in a file in ``from_dir``: relative inside one checkout, else absolute."""
    target = Path(target).resolve()
    from_dir = Path(from_dir).resolve()
    common = Path(os.path.commonpath([target, from_dir]))
    if common == Path(common.anchor) or len(common.parts) < 3:
        return str(target)
    return os.path.relpath(target, from_dir)


def joint_mapping(desc: RobotDescription, q) -> dict[str, float]:
    return dict(zip(desc.joints, rounded(q, 6)))


def problem_dict(pid: str, robot_ref: str, scene_ref: str, desc: RobotDescription, start, goal) -> dict:
    return {"id": pid, "robot": robot_ref, "scene": scene_ref,
            "start": joint_mapping(desc, start), "goal": joint_mapping(desc, goal)}


def _primitive(shape: Shape) -> dict | None:
    if shape.kind == "box":
        return {"type": "box", "dimensions": rounded(shape.size)}
    if shape.kind == "cylinder":
        radius, length = shape.size
        return {"type": "cylinder", "dimensions": rounded([length, radius])}
    if shape.kind == "sphere":
        return {"type": "sphere", "dimensions": rounded(shape.size)}
    return None


def moveit_scene(scene: Scene, frame: str) -> dict:
    """A PlanningScene with every obstacle in the robot root frame."""
    objects = []
    for o in scene.obstacles:
        entry = {"id": o.name, "header": {"frame_id": frame}}
        prim = _primitive(o.shape)
        pose = pose_to_dict(o.pose)
        if prim is not None:
            entry["primitives"] = [prim]
            entry["primitive_poses"] = [pose]
        else:
            entry["meshes"] = [{"vertices": [rounded(v) for v in np.asarray(o.shape.vertices)],
                                "triangles": [[int(i) for i in t] for t in np.asarray(o.shape.faces)]}]
            entry["mesh_poses"] = [pose]
        objects.append(entry)
    return {"name": scene.name, "world": {"collision_objects": objects}}


def moveit_request(desc: RobotDescription, start, goal, planning_time: float) -> dict:
    names = list(desc.joints) + list(desc.other_joints)
    values = rounded(start, 6) + rounded(desc.other_joints.values(), 6)
    req = {
        "planner_id": "RRTConnect",
        "allowed_planning_time": float(planning_time),
        "num_planning_attempts": 1,
        "start_state": {"joint_state": {"name": names, "position": values}},
        "goal_constraints": [{"joint_constraints": [
            {"joint_name": n, "position": v, "tolerance_above": 0.001, "tolerance_below": 0.001, "weight": 1.0}
            for n, v in zip(desc.joints, rounded(goal, 6))]}],
    }
    if desc.group:
        req = {"group_name": desc.group, **req}
    return req
