"""Scenes: obstacles around the robot, from our YAML or MoveIt's PlanningScene.

Our format (positions in metres, orientations as quaternions x, y, z, w)::

    name: box
    base_offset:                 # optional: pose of the scene frame in the robot base frame
      position: [0.3, -0.2, -0.95]
      orientation: [0, 0, 0.707, -0.707]
    objects:
      - {name: base, box: [0.7, 0.7, 0.04], position: [0.8, 0, 0.44]}
      - {name: can, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0, 0.55]}
      - {name: ball, sphere: 0.1, position: [0.5, 0.5, 1.0]}
      - {name: bunny, mesh: bunny.stl, scale: [1, 1, 1], position: [...], orientation: [...]}
    octomap: scene.bt            # optional: an OctoMap file, in the scene frame
    include: box.yaml            # optional: also the objects of another scene file

``include`` lets one scene stand for several robots: ``baxter_box.yaml`` is
``box.yaml`` seen from where Baxter stands (its own ``base_offset``).

Objects are given in the scene frame; each becomes ``base_offset @ pose`` in
the robot base frame, so a whole scene can be moved for a robot that stands
differently (Baxter's per-class offsets). A file with a top-level ``world``
key is read as a MoveIt PlanningScene instead (see :mod:`.moveit`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..geometry import Shape, load_mesh, matrix_to_quat, pose_matrix
from ..robot.collision import Obstacle
from ..yamlio import Fields, load_yaml
from .moveit import planning_scene_obstacles

SHAPE_KEYS = ("box", "cylinder", "sphere", "mesh")
OBJECT_FIELDS = {"name", *SHAPE_KEYS, "scale", "position", "orientation"}
SCENE_FIELDS = {"name", "base_offset", "objects", "octomap", "include"}


@dataclass
class Scene:
    name: str
    file: str
    obstacles: list[Obstacle]  # in the robot base frame
    octomap: Path | None = None
    base_offset: np.ndarray = field(default_factory=lambda: np.eye(4))

    def to_dict(self) -> dict:
        """Our YAML form (meshes are written by file)."""
        objs = []
        inv = np.linalg.inv(self.base_offset)
        for o in self.obstacles:
            pose = inv @ o.pose
            entry = {"name": o.name}
            s = o.shape
            if s.kind == "box":
                entry["box"] = list(s.size)
            elif s.kind == "cylinder":
                entry["cylinder"] = {"radius": s.size[0], "length": s.size[1]}
            elif s.kind == "sphere":
                entry["sphere"] = s.size[0]
            else:
                entry["mesh"] = s.source
            entry["position"] = [float(v) for v in pose[:3, 3]]
            entry["orientation"] = [float(v) for v in matrix_to_quat(pose[:3, :3])]
            objs.append(entry)
        out = {"name": self.name, "objects": objs}
        if not np.allclose(self.base_offset, np.eye(4)):
            out["base_offset"] = {"position": [float(v) for v in self.base_offset[:3, 3]],
                                  "orientation": [float(v) for v in matrix_to_quat(self.base_offset[:3, :3])]}
        if self.octomap:
            out["octomap"] = str(self.octomap)
        return out


def read_pose(f: Fields) -> np.ndarray:
    position = f.floats("position", length=3, default=[0.0, 0.0, 0.0])
    orientation = f.floats("orientation", length=4, default=[0.0, 0.0, 0.0, 1.0])
    if np.linalg.norm(orientation) < 1e-9:
        raise f.error("orientation", "a zero quaternion is not a rotation")
    return pose_matrix(position, orientation)


def _read_shape(f: Fields, base: Path) -> Shape:
    present = [k for k in SHAPE_KEYS if k in f.data]
    if len(present) != 1:
        raise UserError(f"give exactly one of {', '.join(SHAPE_KEYS)}, found {present or 'none'}",
                        file=f.file, field=f.prefix)
    kind = present[0]
    if kind == "box":
        size = f.floats("box", length=3)
        if min(size) <= 0:
            raise f.error("box", f"sizes must be positive, got {size}")
        return Shape("box", tuple(size))
    if kind == "sphere":
        return Shape("sphere", (float(f.number("sphere", low=0, strict_low=True)),))
    if kind == "cylinder":
        c = f.sub("cylinder")
        c.reject_unknown({"radius", "length"})
        return Shape("cylinder", (float(c.number("radius", low=0, strict_low=True)),
                                  float(c.number("length", low=0, strict_low=True))))
    path = Path(f.str("mesh"))
    path = path if path.is_absolute() else base / path
    if not path.exists():
        raise f.error("mesh", f"mesh file {path} not found")
    scale = f.floats("scale", length=3, default=[1.0, 1.0, 1.0])
    return load_mesh(path, scale)


def load_scene(path: str | Path) -> Scene:
    path = Path(path)
    data = load_yaml(path)
    if isinstance(data, dict) and "world" in data:
        return Scene(str(data.get("name") or path.stem), str(path), planning_scene_obstacles(data, path))
    return scene_from_dict(data, path)


def scene_from_dict(data, path: str | Path) -> Scene:
    path = Path(path)
    f = Fields(data, path)
    f.reject_unknown(SCENE_FIELDS)
    offset = read_pose(f.sub("base_offset")) if f.has("base_offset") else np.eye(4)
    if f.has("base_offset"):
        f.sub("base_offset").reject_unknown({"position", "orientation"})
    objects = f.get("objects") or []
    if not isinstance(objects, list):
        raise f.error("objects", "expected a list of objects")
    obstacles, names = [], set()
    if f.has("include"):
        inc_path = path.parent / f.str("include")
        if inc_path.resolve() == path.resolve():
            raise f.error("include", "a scene cannot include itself")
        included = load_scene(inc_path)
        for o in included.obstacles:
            obstacles.append(Obstacle(o.name, o.shape, offset @ np.linalg.inv(included.base_offset) @ o.pose))
            names.add(o.name)
    for i, raw in enumerate(objects):
        of = Fields(raw, path, f"objects[{i}]")
        of.reject_unknown(OBJECT_FIELDS)
        name = of.str("name", default=f"object{i}")
        if name in names:
            raise of.error("name", f"{name!r} is used twice")
        names.add(name)
        shape = _read_shape(of, path.parent)
        obstacles.append(Obstacle(name, shape, offset @ read_pose(of)))
    octomap = None
    if f.has("octomap"):
        octomap = Path(f.str("octomap"))
        octomap = octomap if octomap.is_absolute() else path.parent / octomap
        if not octomap.exists():
            raise f.error("octomap", f"file {octomap} not found")
    return Scene(f.str("name", default=path.stem), str(path), obstacles, octomap, offset)
