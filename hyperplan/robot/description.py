"""Our planning description of a robot (YAML), and the URDF/SRDF it points at.

A robot file says where its URDF and SRDF are, which joints are planned (in
state-vector order), what every other movable joint is held at, the end
effector, the home pose, and which link pairs may touch. Nothing about a
particular robot is known to the code: Fetch, Baxter, Panda and UR5 are
just files under ``robots/``.

Paths are relative to the YAML file; ``{models}`` expands to the cache of the
benchmark's models (fetched on first use, see :mod:`hyperplan.robot.models`).
``packages:`` maps ROS package names to folders for the URDF's
``package://`` mesh URIs (the lookup order is in :mod:`hyperplan.robot.uris`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yourdfpy

from ..errors import UserError
from ..yamlio import Fields, load_yaml
from .kinematics import URDFJoint
from .models import models_dir
from .srdf import SRDF, group_joints, read_srdf
from .uris import MeshResolver

ROBOT_FIELDS = {
    "name", "identity", "urdf", "srdf", "group", "joints", "continuous", "other_joints",
    "end_effector", "home", "velocity_limits", "allowed_collisions",
    "extra_allowed_collisions", "projection_joints", "base_link", "packages", "collision_meshes", "spheres",
}


@dataclass
class RobotDescription:
    name: str
    file: str
    urdf_path: Path
    srdf_path: Path | None
    group: str | None
    joints: list[str]
    lower: np.ndarray
    upper: np.ndarray
    continuous: list[bool]
    velocity_limits: np.ndarray
    other_joints: dict[str, float]
    end_effector: str
    home: np.ndarray
    allowed_pairs: set[frozenset[str]]
    projection_joints: list[int]
    urdf_joints: list[URDFJoint] = field(repr=False)
    urdf: yourdfpy.URDF = field(repr=False)
    root_link: str = ""
    packages: dict[str, Path] = field(default_factory=dict)
    #: link -> mesh that replaces the URDF's collision elements of that link (None: no collision geometry)
    collision_meshes: dict[str, Path | None] = field(default_factory=dict)
    spheres_path: Path | None = None  # a spherized URDF for collision: spheres
    #: what loading decided on the user's behalf (fixed joints of the group skipped, ...)
    notes: list[str] = field(default_factory=list)
    #: where allowed_collisions came from: "srdf", "file", "list" or "none"
    allowed_source: str = "none"

    @property
    def dof(self) -> int:
        return len(self.joints)

    def in_bounds(self, q: np.ndarray) -> bool:
        return bool(np.all(q >= self.lower) and np.all(q <= self.upper))


def _expand(path_text: str, base: Path) -> Path:
    if "{models}" in path_text:
        path_text = path_text.replace("{models}", str(models_dir()))
    p = Path(path_text).expanduser()
    return p if p.is_absolute() else (base / p)


def mesh_resolver(robot_dir: Path, packages: dict[str, Path] | None = None) -> MeshResolver:
    """Maps the URDF's mesh URIs to files, in the order :mod:`hyperplan.robot.uris` documents."""
    return MeshResolver(robot_dir, packages)


def read_packages(f: Fields, base: Path) -> dict[str, Path]:
    """The ``packages:`` map (package name -> folder, relative to the robot YAML)."""
    value = f.get("packages") or {}
    if not isinstance(value, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in value.items()):
        raise f.error("packages", "expected a mapping package name -> folder")
    out = {}
    for name, folder in value.items():
        path = _expand(folder, base)
        if not path.is_dir():
            raise f.error("packages", f"{name}: folder {path} not found")
        out[name] = path
    return out


def load_urdf(path: Path, packages: dict[str, Path] | None = None) -> yourdfpy.URDF:
    if not path.exists():
        raise UserError("URDF file not found", file=str(path))
    try:
        return yourdfpy.URDF.load(
            str(path), load_meshes=False, build_scene_graph=False, load_collision_meshes=False,
            filename_handler=mesh_resolver(path.parent, packages))
    except (ET.ParseError, ValueError) as exc:
        raise UserError(f"could not read URDF: {exc}", file=str(path)) from None


def urdf_joints(urdf: yourdfpy.URDF) -> list[URDFJoint]:
    out = []
    for j in urdf.robot.joints:
        origin = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
        axis = np.array([1.0, 0.0, 0.0]) if j.axis is None else np.asarray(j.axis, dtype=float)
        norm = np.linalg.norm(axis)
        out.append(URDFJoint(j.name, j.type, j.parent, j.child, origin,
                             axis / norm if norm > 0 else axis))
    return out


def root_link(joints: list[URDFJoint], links: list[str]) -> str:
    children = {j.child for j in joints}
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        raise ValueError(f"expected one root link, found {roots}")
    return roots[0]


def load_robot(path: str | Path, require_allowed: bool = True) -> RobotDescription:
    path = Path(path)
    f = Fields(load_yaml(path), path)
    f.reject_unknown(ROBOT_FIELDS)
    base = path.parent
    name = f.str("name")
    f.str("identity", default=None)   # checked here, read by hyperplan.robot.identity
    urdf_path, srdf_path = _model_files(f, base)
    packages = read_packages(f, base)
    urdf = load_urdf(urdf_path, packages)
    joints = urdf_joints(urdf)
    link_names = [link.name for link in urdf.robot.links]
    root = f.str("base_link", default=None) or root_link(joints, link_names)
    srdf = read_srdf(srdf_path) if srdf_path else SRDF()
    group = f.str("group", default=None)
    active, notes = _planned_joints(f, srdf, srdf_path, group, joints, urdf_path)
    urdf_by_name = {j.name: j for j in urdf.robot.joints}
    lo_a, hi_a, cont, vel = _joint_bounds(f, active, urdf_by_name)
    other = _other_joints(f, joints, active, urdf_path)
    ee = f.str("end_effector")
    if ee not in link_names:
        raise f.error("end_effector", f"{ee!r} is not a link of {urdf_path.name}")
    home = np.array(f.floats("home", length=len(active)))
    bad = np.nonzero((home < lo_a) | (home > hi_a))[0]
    if bad.size:
        i = int(bad[0])
        raise f.error("home", f"{active[i]} = {home[i]} is outside [{lo_a[i]}, {hi_a[i]}]")
    pairs, allowed_source = _allowed_pairs(f, base, srdf_path, srdf.disabled, require_allowed, notes)
    proj = _projection_joints(f, active, urdf_by_name)
    collision_meshes = _collision_meshes(f, base, link_names)
    spheres_path = _expand(f.str("spheres"), base) if f.has("spheres") else None
    if spheres_path is not None and not spheres_path.exists():
        raise f.error("spheres", f"sphere file {spheres_path} not found")

    return RobotDescription(
        name=name, file=str(path), urdf_path=urdf_path, srdf_path=srdf_path, group=group,
        collision_meshes=collision_meshes, joints=active, lower=lo_a, upper=hi_a, continuous=cont,
        velocity_limits=vel, other_joints=other, end_effector=ee, home=home,
        allowed_pairs=pairs, projection_joints=proj, urdf_joints=joints, urdf=urdf, root_link=root,
        packages=packages, spheres_path=spheres_path, notes=notes, allowed_source=allowed_source)


def _model_files(f: Fields, base: Path) -> tuple[Path, Path | None]:
    """The robot's URDF and SRDF (None without one), each checked to exist."""
    urdf_path = _expand(f.str("urdf"), base)
    srdf_path = _expand(f.str("srdf"), base) if f.has("srdf") else None
    for key, p in (("urdf", urdf_path), ("srdf", srdf_path)):
        if p is not None and not p.is_file():
            raise f.error(key, f"file {p} not found" + (" (run `hyperplan fetch-models` for the model cache)"
                                                      if "{models}" in f.str(key) else ""))
    return urdf_path, srdf_path


def _planned_joints(f: Fields, srdf: SRDF, srdf_path: Path | None, group: str | None, joints,
                    urdf_path: Path) -> tuple[list[str], list[str]]:
    """The planned joints (``joints:``, else the SRDF group's moving joints) and notes on them."""
    by_name = {j.name: j for j in joints}
    notes: list[str] = []
    if group is not None:
        if srdf_path is None:
            raise f.error("group", f"{group!r} names an SRDF group, but the robot has no srdf")
        if group not in srdf.groups:
            raise f.error("group", f"{group!r} is not a group of {srdf_path}; groups: "
                                   f"{', '.join(srdf.groups) or 'none'}")
    if f.has("joints"):
        active = f.strings("joints")
        for jn in active:
            if jn not in by_name:
                raise f.error("joints", f"{jn!r} is not a joint of {urdf_path.name}")
            if by_name[jn].type not in ("revolute", "continuous", "prismatic"):
                raise f.error("joints", f"{jn!r} is a {by_name[jn].type} joint; planned joints must move")
        twice = [jn for i, jn in enumerate(active) if jn in active[:i]]
        if twice:
            raise f.error("joints", f"{twice[0]!r} is listed twice")
    elif group:
        try:
            active, notes = group_joints(srdf, group, {j.name: j.type for j in joints},
                                         {j.child: (j.name, j.parent) for j in joints}, urdf_path.name)
        except UserError as exc:
            raise f.error("group", f"{exc.detail} (in {srdf_path.name}; no joints: field, so the "
                                   "group's moving joints are planned)") from None
    else:
        raise f.error("joints", "missing: list the planned joints or name an SRDF group")
    return active, notes


def _joint_bounds(f: Fields, active: list[str], urdf_by_name: dict) -> tuple[np.ndarray, np.ndarray, list[bool],
                                                                            np.ndarray]:
    """Lower and upper limits, continuity and velocity limits of the planned joints."""
    continuous_names = set(f.strings("continuous", default=[]) or [])
    for jn in sorted(continuous_names):
        if jn not in active:
            raise f.error("continuous", f"{jn!r} is not one of the planned joints")
        _check_continuous(urdf_by_name[jn], f)
    lower, upper, cont, vel = [], [], [], []
    given_vel = f.get("velocity_limits") or {}
    if not isinstance(given_vel, dict):
        raise f.error("velocity_limits", "expected a mapping joint -> rad/s or m/s")
    for jn in active:
        uj = urdf_by_name[jn]
        is_cont = jn in continuous_names or uj.type == "continuous"
        if is_cont:
            lo, hi = -math.pi, math.pi
        else:
            if uj.limit is None or uj.limit.lower is None or uj.limit.upper is None:
                raise f.error("joints", f"{jn!r} has no position limits in the URDF; list it under continuous")
            lo, hi = float(uj.limit.lower), float(uj.limit.upper)
        v = given_vel.get(jn, uj.limit.velocity if uj.limit is not None else None)
        if v is None or v <= 0:
            raise f.error("velocity_limits", f"no positive velocity limit for {jn!r} (URDF has none)")
        lower.append(lo)
        upper.append(hi)
        cont.append(is_cont)
        vel.append(float(v))
    return np.array(lower), np.array(upper), cont, np.array(vel)


def _other_joints(f: Fields, joints, active: list[str], urdf_path: Path) -> dict[str, float]:
    """``other_joints``: a value for every movable joint that is not planned."""
    other = f.get("other_joints") or {}
    if not isinstance(other, dict):
        raise f.error("other_joints", "expected a mapping joint -> value")
    by_name = {j.name: j for j in joints}
    for jn in other:
        if jn not in by_name:
            raise f.error("other_joints", f"{jn!r} is not a joint of {urdf_path.name}")
        if jn in active:
            raise f.error("other_joints", f"{jn!r} is a planned joint")
    missing = [j.name for j in joints if j.type != "fixed" and j.name not in active and j.name not in other]
    if missing:
        raise f.error("other_joints", f"no value for movable joint(s) {', '.join(missing)}")
    return {k: float(v) for k, v in other.items()}


def _allowed_pairs(f: Fields, base: Path, srdf_path: Path | None, srdf_pairs, require_allowed: bool,
                   notes: list[str]) -> tuple[set, str]:
    """The link pairs whose collisions are allowed, and where they came from (srdf, file, list, none)."""
    allowed_spec = f.get("allowed_collisions", "srdf" if srdf_path else None)
    allowed_source = "file" if isinstance(allowed_spec, str) else "list" if isinstance(allowed_spec, list) else "none"
    if allowed_spec == "srdf":
        if not srdf_path:
            raise f.error("allowed_collisions", "'srdf' needs an srdf file")
        pairs = set(srdf_pairs)
        allowed_source = "srdf"
    elif allowed_spec is None and not require_allowed:
        pairs = set()
    elif allowed_spec is None:
        raise f.error("allowed_collisions",
                      "missing: no SRDF; compute pairs with `hyperplan robot allowed-collisions` and list them")
    elif isinstance(allowed_spec, str):
        pairs_path = _expand(allowed_spec, base)
        # computing the pairs (require_allowed=False) may be what will write this file
        pairs = (_read_pairs(pairs_path, f, "allowed_collisions") if require_allowed or pairs_path.exists()
                 else set())
        if not pairs_path.exists():
            notes.append(f"allowed_collisions: {pairs_path} does not exist yet: no pair is allowed")
    elif isinstance(allowed_spec, list):
        pairs = _pairs_from_list(allowed_spec, f, "allowed_collisions")
    else:
        raise f.error("allowed_collisions", "expected 'srdf', a file of pairs, or a list of [link, link]")
    if f.has("extra_allowed_collisions"):
        pairs |= _pairs_from_list(f.get("extra_allowed_collisions"), f, "extra_allowed_collisions")
    return pairs, allowed_source


def _projection_joints(f: Fields, active: list[str], urdf_by_name: dict) -> list[int]:
    """Indices of the joints the shoulder projection uses (default: the first two revolute ones)."""
    proj_names = f.strings("projection_joints", default=None)
    if proj_names is None:
        revolute = [i for i, jn in enumerate(active) if urdf_by_name[jn].type != "prismatic"]
        return revolute[:2]
    for jn in proj_names:
        if jn not in active:
            raise f.error("projection_joints", f"{jn!r} is not one of the planned joints")
    return [active.index(jn) for jn in proj_names]


def _collision_meshes(f: Fields, base: Path, link_names: list[str]) -> dict[str, Path | None]:
    """``collision_meshes: {link: mesh file or null}``: replace a link's collision geometry."""
    value = f.get("collision_meshes") or {}
    if not isinstance(value, dict):
        raise f.error("collision_meshes", "expected a mapping link -> mesh file (or null for none)")
    out: dict[str, Path | None] = {}
    for link, mesh in value.items():
        if link not in link_names:
            raise f.error("collision_meshes", f"{link!r} is not a link of the URDF")
        if mesh is None:
            out[link] = None
            continue
        if not isinstance(mesh, str):
            raise f.error("collision_meshes", f"{link}: expected a mesh file or null, got {mesh!r}")
        path = _expand(mesh, base)
        if not path.is_file():
            raise f.error("collision_meshes", f"{link}: mesh file {path} not found")
        out[link] = path
    return out


#: how far short of a full turn a revolute joint's limits may be and still be treated as continuous
FULL_TURN_TOLERANCE = 1e-3


def _check_continuous(joint, f: Fields) -> None:
    """A joint listed under ``continuous`` must turn without limits: a URDF continuous joint, or a
    revolute one whose limits span a full turn (URDFs often clip those at +-3.14159). Anything else
    planned as continuous would give paths through its limits."""
    if joint.type == "continuous":
        return
    if joint.type != "revolute":
        raise f.error("continuous", f"{joint.name!r} is a {joint.type} joint; only revolute joints can be continuous")
    lim = joint.limit
    if lim is None or lim.lower is None or lim.upper is None:
        return
    span = float(lim.upper) - float(lim.lower)
    if span < 2 * math.pi - FULL_TURN_TOLERANCE:
        raise f.error("continuous", f"{joint.name!r} is limited to [{float(lim.lower):.6g}, {float(lim.upper):.6g}] "
                                    f"in the URDF (less than a full turn); planning it as continuous would give "
                                    "paths that break its limits")


def _pairs_from_list(value, f: Fields, key: str) -> set[frozenset[str]]:
    if not isinstance(value, list) or not all(
            isinstance(p, (list, tuple)) and len(p) == 2 and all(isinstance(x, str) for x in p) for p in value):
        raise f.error(key, "expected a list of [link, link] pairs")
    return {frozenset(p) for p in value}


def _read_pairs(path: Path, f: Fields, key: str) -> set[frozenset[str]]:
    data = load_yaml(path)
    pairs = data.get("allowed_collisions") if isinstance(data, dict) else data
    return _pairs_from_list(pairs, Fields({key: pairs}, path), key)
