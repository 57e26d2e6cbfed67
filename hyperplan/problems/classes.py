"""Scene classes: a nominal scene, how it varies, what to grasp, where each robot stands.

A class file (``scenes/classes/<name>.yaml``) describes a family of problems,
as MotionBenchMaker's problem configs do: ``name``, ``objects`` (the nominal
scene, entries as in our scene YAML), ``variation`` (uniform in [-b, +b]),
``grasp`` (targets, offset, tolerances) and ``robots`` (per robot: robot
file, ``base_offset``, ``ee_offset``). Every field is checked. The format,
the placement convention (object = V·B·O·L) and the evidence for it are in
``docs/problem-classes.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import UserError
from ..geometry import pose_matrix
from ..scene.scene import scene_from_dict
from ..yamlio import Fields, load_yaml

CLASS_FIELDS = {"name", "mbm_name", "description", "objects", "variation", "grasp", "robots"}
VARIATION_FIELDS = {"scene", "objects"}
BOUNDS_FIELDS = {"position", "rpy"}
OBJECT_VARIATION_FIELDS = {"names", "position", "rpy"}
GRASP_FIELDS = {"objects", "offset", "position_tolerance", "orientation_tolerance"}
PLACEMENT_FIELDS = {"robot", "base_offset", "ee_offset", "grasp_objects"}
POSE_FIELDS = {"position", "orientation"}


def repo_root() -> Path:
    """The checkout holding ``robots/`` and ``scenes/`` (the package's parent folder)."""
    return Path(__file__).resolve().parents[2]


def classes_dir() -> Path:
    return repo_root() / "scenes" / "classes"


def available_classes() -> list[str]:
    d = classes_dir()
    return sorted(p.stem for p in d.glob("*.yaml")) if d.is_dir() else []


@dataclass(frozen=True)
class Bounds:
    """Uniform variation: translation in [-position, position], rpy in [-rpy, rpy]."""

    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        """A 4x4 transform; always draws six numbers, so streams stay aligned."""
        p = np.asarray(self.position)
        a = np.asarray(self.rpy)
        t = rng.uniform(-1.0, 1.0, 3) * p
        angles = rng.uniform(-1.0, 1.0, 3) * a
        m = np.eye(4)
        m[:3, :3] = Rotation.from_euler("xyz", angles).as_matrix()
        m[:3, 3] = t
        return m


@dataclass(frozen=True)
class Placement:
    """Where one robot stands for this class and which of its frames grasps."""

    key: str
    robot: Path
    base_offset: np.ndarray
    ee_offset: np.ndarray
    grasp_objects: tuple[str, ...]


@dataclass
class SceneClass:
    name: str
    file: str
    mbm_name: str | None
    objects: list[dict]                     # nominal entries, our scene YAML syntax
    scene_variation: Bounds
    object_variations: list[tuple[tuple[str, ...], Bounds]]
    grasp_objects: tuple[str, ...]
    grasp_offset: np.ndarray
    position_tolerance: float
    orientation_tolerance: float
    robots: dict[str, Placement] = field(default_factory=dict)

    def placement(self, key: str) -> Placement:
        if key not in self.robots:
            raise UserError(f"class {self.name!r} has no placement for robot {key!r}; "
                            f"robots: {', '.join(self.robots) or 'none'}", file=self.file, field="robots")
        return self.robots[key]

    def sample(self, rng: np.random.Generator, placement: Placement) -> "Sample":
        """One instance's scene (as our scene YAML dict, rounded) and its grasp target.

        Draws, in this order: the whole-scene variation (6 numbers), each
        object variation in file order (6 numbers per named object), then
        the target object.
        """
        scene_tf = self.scene_variation.sample(rng) @ placement.base_offset
        local: dict[str, np.ndarray] = {}
        for names, bounds in self.object_variations:
            for n in names:
                local[n] = bounds.sample(rng)
        target = placement.grasp_objects[int(rng.integers(len(placement.grasp_objects)))]
        objects = []
        for entry in self.objects:
            pose = pose_matrix(entry.get("position", [0, 0, 0]), entry.get("orientation", [0, 0, 0, 1]))
            if entry["name"] in local:
                pose = pose @ local[entry["name"]]
            out = {k: v for k, v in entry.items() if k not in ("position", "orientation")}
            out.update(pose_to_dict(pose))
            objects.append(out)
        return Sample(pose_to_dict(scene_tf), objects, target)


@dataclass
class Sample:
    base_offset: dict      # {position, orientation}, rounded
    objects: list[dict]    # scene YAML entries, rounded
    target: str


def rounded(values, digits: int = 6) -> list[float]:
    out = []
    for v in values:
        r = round(float(v), digits)
        out.append(0.0 if r == 0 else r)  # no -0.0 in files
    return out


def pose_to_dict(m: np.ndarray, digits: int = 6) -> dict:
    """``{position, orientation}`` of a 4x4 pose, rounded, quaternion with w >= 0."""
    q = Rotation.from_matrix(m[:3, :3]).as_quat()  # x, y, z, w
    if q[3] < 0:
        q = -q
    return {"position": rounded(m[:3, 3], digits), "orientation": rounded(q, digits)}


def _pose(f: Fields, key: str) -> np.ndarray:
    if not f.has(key):
        return np.eye(4)
    sub = f.sub(key)
    sub.reject_unknown(POSE_FIELDS)
    pos = sub.floats("position", length=3, default=[0.0, 0.0, 0.0])
    ori = sub.floats("orientation", length=4, default=[0.0, 0.0, 0.0, 1.0])
    if np.linalg.norm(ori) < 1e-9:
        raise sub.error("orientation", "a zero quaternion is not a rotation")
    return pose_matrix(pos, ori)


def _bounds(f: Fields, allowed: set[str]) -> Bounds:
    f.reject_unknown(allowed)
    pos = f.floats("position", length=3, default=[0.0, 0.0, 0.0])
    rpy = f.floats("rpy", length=3, default=[0.0, 0.0, 0.0])
    for key, vals in (("position", pos), ("rpy", rpy)):
        if min(vals) < 0:
            raise f.error(key, f"bounds are half-widths and must be >= 0, got {vals}")
    return Bounds(tuple(pos), tuple(rpy))


def resolve_class_path(name_or_path: str | Path) -> Path:
    """``box`` names ``scenes/classes/box.yaml``; anything with a suffix or a slash is a path."""
    text = str(name_or_path)
    if text.endswith((".yaml", ".yml")) or "/" in text:
        p = Path(text)
        if not p.exists():
            raise UserError("class file not found", file=text)
        return p
    p = classes_dir() / f"{text}.yaml"
    if not p.exists():
        raise UserError(f"unknown class {text!r}; classes: {', '.join(available_classes()) or 'none'} "
                        f"(in {classes_dir()}), or give a class file path", field="--class")
    return p


def load_class(name_or_path: str | Path) -> SceneClass:
    path = resolve_class_path(name_or_path)
    f = Fields(load_yaml(path), path)
    f.reject_unknown(CLASS_FIELDS)
    name = f.str("name", default=path.stem)
    raw_objects = f.require("objects")
    if not isinstance(raw_objects, list) or not raw_objects:
        raise f.error("objects", "expected a non-empty list of scene objects")
    # shapes, names and poses are checked by the scene reader itself
    nominal = scene_from_dict({"name": name, "objects": raw_objects}, path)
    names = [o.name for o in nominal.obstacles]
    for i, entry in enumerate(raw_objects):
        if "name" not in entry:
            raise f.error(f"objects[{i}]", "every object of a class needs a name")

    var = f.sub("variation", default={})
    var.reject_unknown(VARIATION_FIELDS)
    scene_var = _bounds(var.sub("scene", default={}), BOUNDS_FIELDS)
    object_vars = []
    raw_ov = var.get("objects") or []
    if not isinstance(raw_ov, list):
        raise var.error("objects", "expected a list of {names, position, rpy}")
    seen: set[str] = set()
    for i, raw in enumerate(raw_ov):
        of = Fields(raw, path, f"variation.objects[{i}]")
        ov_names = of.strings("names")
        for n in ov_names:
            if n not in names:
                raise of.error("names", f"{n!r} is not an object of this class; objects: {', '.join(names)}")
            if n in seen:
                raise of.error("names", f"{n!r} varies twice")
            seen.add(n)
        object_vars.append((tuple(ov_names), _bounds(of, OBJECT_VARIATION_FIELDS)))

    g = f.sub("grasp")
    g.reject_unknown(GRASP_FIELDS)
    grasp_objects = tuple(g.strings("objects"))
    if not grasp_objects:
        raise g.error("objects", "name at least one object to grasp")
    for n in grasp_objects:
        if n not in names:
            raise g.error("objects", f"{n!r} is not an object of this class; objects: {', '.join(names)}")
    grasp_offset = _pose(g, "offset")
    pos_tol = float(g.number("position_tolerance", default=0.01, low=0, strict_low=True))
    ori_tol = float(g.number("orientation_tolerance", default=0.01, low=0, strict_low=True))

    robots_f = f.sub("robots")
    if not robots_f.data:
        raise f.error("robots", "give at least one robot placement")
    robots = {}
    for key in robots_f.data:
        rf = robots_f.sub(key)
        rf.reject_unknown(PLACEMENT_FIELDS)
        robot_path = (path.parent / rf.str("robot")).resolve()
        if not robot_path.exists():
            raise rf.error("robot", f"robot file {robot_path} not found")
        own = tuple(rf.strings("grasp_objects", default=None) or grasp_objects)
        for n in own:
            if n not in names:
                raise rf.error("grasp_objects", f"{n!r} is not an object of this class")
        robots[str(key)] = Placement(str(key), robot_path, _pose(rf, "base_offset"), _pose(rf, "ee_offset"), own)

    return SceneClass(name, str(path), f.str("mbm_name", default=None), [dict(o) for o in raw_objects],
                      scene_var, object_vars, grasp_objects, grasp_offset, pos_tol, ori_tol, robots)


def grasp_target(object_pose: np.ndarray, grasp_offset: np.ndarray, ee_offset: np.ndarray) -> np.ndarray:
    """Pose the end-effector link must reach: object · grasp offset · ee_offset⁻¹."""
    return object_pose @ grasp_offset @ np.linalg.inv(ee_offset)
