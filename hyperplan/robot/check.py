"""``hyperplan robot check``: what HyperPlan made of a robot file, before any problem exists.

Where each collision mesh resolved (and by which lookup rule), the planned
joints with their limits, what the segment fraction means in radians for
this robot, and whether ``home`` is collision-free: a new robot's most
common first failure is an SRDF without ``disable_collisions`` (adjacent
links touch at home, so no problem starting there can be planned), and
that is cheaper to learn here than from a failed ``plan``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import fcl
import numpy as np

from ..planning.job import DEFAULT_SEGMENT_FRACTION
from .collision import collide_objects, fcl_transform, self_collision_pairs
from .description import RobotDescription, mesh_resolver
from .kinematics import Kinematics
from .links import link_geometries



@dataclass
class MeshInfo:
    link: str
    uri: str
    path: Path
    rule: str   # which lookup rule found it (robot YAML packages, ROS_PACKAGE_PATH, beside the URDF, ...)


@dataclass
class RobotCheck:
    desc: RobotDescription
    meshes: list[MeshInfo] = field(default_factory=list)
    extent: float = 0.0                      # the state space's longest distance (radians / metres)
    home_contacts: list[tuple[str, str]] = field(default_factory=list)


def state_space_extent(desc: RobotDescription) -> float:
    """OMPL's maximum extent of the planning space: the diagonal of the joint-limit box.

    Both engines plan in a RealVectorStateSpace over the planned joints'
    limits (continuous joints as [-pi, pi]), whose extent is that diagonal;
    the longest valid segment is ``segment_fraction`` times it.
    """
    return float(np.linalg.norm(np.asarray(desc.upper) - np.asarray(desc.lower)))


def collision_meshes(desc: RobotDescription) -> list[MeshInfo]:
    """Every collision mesh of the robot with the file it resolved to (a missing one is a UserError)."""
    resolver = mesh_resolver(Path(desc.urdf_path).parent, desc.packages)
    out = []
    for link in desc.urdf.robot.links:
        if link.name in desc.collision_meshes:
            mesh = desc.collision_meshes[link.name]
            if mesh is not None:
                out.append(MeshInfo(link.name, str(mesh), Path(mesh), "robot YAML collision_meshes"))
            continue
        for col in link.collisions:
            if col.geometry.mesh is None:
                continue
            uri = col.geometry.mesh.filename
            path = resolver.resolve(uri, what=f"link {link.name}: collision mesh", file=str(desc.urdf_path))
            rule = next(where for where, p in resolver.candidates(uri) if p == path)
            out.append(MeshInfo(link.name, uri, path, rule))
    return out


def touching_links(desc: RobotDescription, q) -> list[tuple[str, str]]:
    """The link pairs in self-collision at ``q`` that the checker would reject (allowed and rigidly
    attached pairs left out, as :class:`~hyperplan.robot.collision.CollisionChecker` does)."""
    geoms = link_geometries(desc)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, desc.other_joints)
    kin.set_frames([(g.link, g.origin) for g in geoms])
    pairs, _ = self_collision_pairs(geoms, desc.allowed_pairs, kin.frame_anchors)
    objs = [fcl.CollisionObject(g.shape.to_fcl(), fcl.Transform()) for g in geoms]
    for obj, t in zip(objs, kin.frames(np.asarray(q, dtype=float)[None, :])[0]):
        obj.setTransform(fcl_transform(t))
    found = []
    for i, j in pairs:
        pair = tuple(sorted((geoms[i].link, geoms[j].link)))
        if pair not in found and collide_objects(objs[i], objs[j]):
            found.append(pair)
    return found


def allowed_collisions_hint(desc: RobotDescription, pairs: list[tuple[str, str]] | None = None) -> str:
    """What to do when links touch at home: compute the allowed pairs (and why they are missing)."""
    adjacent = {frozenset((j.parent, j.child)) for j in desc.urdf_joints}
    why = ""
    if desc.allowed_source == "srdf" and not desc.allowed_pairs:
        why = (f"{Path(desc.srdf_path).name} has no disable_collisions, and allowed_collisions: srdf "
               "(the default with an SRDF) takes only those; ")
    elif pairs and any(frozenset(p) in adjacent for p in pairs):
        why = "adjacent links (joined by one joint) touch and are not allowed to; "
    out = Path(desc.file).parent / "allowed.yaml"   # as the user named the robot file, relative or not
    return (f"{why}if these links may touch, run `hyperplan robot allowed-collisions {desc.file} "
            f"--output {out}` and set allowed_collisions: allowed.yaml in {desc.file}")


def self_contact(desc: RobotDescription, contact: str | None) -> bool:
    """Whether a checker's contact text (``A touches B``) is between two of the robot's links."""
    if not contact or " touches " not in contact:
        return False
    links = {link.name for link in desc.urdf.robot.links}
    a, _, b = contact.partition(" touches ")
    return a in links and b in links


def check_robot(desc: RobotDescription) -> RobotCheck:
    return RobotCheck(desc, collision_meshes(desc), state_space_extent(desc), touching_links(desc, desc.home))


def format_check(c: RobotCheck, segment_fraction: float = DEFAULT_SEGMENT_FRACTION) -> list[str]:
    d = c.desc
    lines = [f"robot {d.name} ({d.file}): {d.dof} planned joints, root link {d.root_link}, "
             f"end effector {d.end_effector}",
             f"  URDF {d.urdf_path}" + (f"; SRDF {d.srdf_path}" + (f", group {d.group}" if d.group else "")
                                        if d.srdf_path else "; no SRDF")]
    lines += [f"  note: {n}" for n in d.notes]
    rules = sorted({m.rule for m in c.meshes})
    lines.append(f"collision meshes: {len(c.meshes)}" + (f" (found by: {', '.join(rules)})" if rules else ""))
    for m in c.meshes:
        shown = "" if m.uri == str(m.path) else f"{m.uri} -> "
        lines.append(f"  {m.link}: {shown}{m.path} [{m.rule}]")
    lines.append("planned joints (state-vector order):")
    width = max(len(j) for j in d.joints)
    by_name = {j.name: j for j in d.urdf_joints}
    for k, jn in enumerate(d.joints):
        kind = by_name[jn].type
        limits = f"[{d.lower[k]:+.4f}, {d.upper[k]:+.4f}]"
        cont = "continuous (wraps at ±pi)" if d.continuous[k] else "limited"
        unit = "m" if kind == "prismatic" else "rad"
        lines.append(f"  {k}: {jn:<{width}}  {kind:<10} {limits} {unit}, {cont}, "
                     f"velocity {d.velocity_limits[k]:g} {unit}/s, home {d.home[k]:+.4f}")
    seg = segment_fraction * c.extent
    widest = float(np.max(d.upper - d.lower))
    lines.append(f"segment fraction {segment_fraction:g}: motions are checked every {seg:.4g} rad "
                 f"(of the space's extent {c.extent:.4g}, the diagonal of the joint limits; the widest joint "
                 f"spans {widest:.4g}, {widest / seg:.0f} checks end to end)" if seg > 0 else
                 f"segment fraction {segment_fraction:g}")
    if seg > 0.05:
        lines.append(f"  note: {seg:.3g} rad between checks is coarse (thin links can pass through obstacles); "
                     f"segment_fraction {0.02 / c.extent:.2g} would check every 0.02 rad")
    pairs = len(d.allowed_pairs)
    lines.append(f"allowed collisions: {pairs} pair(s) from {d.allowed_source}")
    if c.home_contacts:
        lines.append(f"home: IN COLLISION: {'; '.join(f'{a} touches {b}' for a, b in c.home_contacts)}")
        lines.append(f"  {allowed_collisions_hint(d, c.home_contacts)}")
    else:
        lines.append("home: collision-free (self-collision; no scene)")
    return lines

