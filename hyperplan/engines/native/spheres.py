"""The sphere model of a robot as the native World takes it (``_native.World(..., spheres=...)``)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ...robot.collision import self_collision_pairs
from ...robot.description import RobotDescription
from ...robot.kinematics import Kinematics
from ...robot.spheres import SphereModel


def sphere_arrays(desc: RobotDescription, model: SphereModel, other_joints: dict[str, float] | None = None,
                  confirm: bool = True) -> dict:
    """Each link's spheres with centres in the frame of the joint it rides on, and the link pairs to test.

    Self pairs follow the mesh checker's rule: different links, not allowed
    to touch, not rigidly attached. ``confirm``: a sphere hit is checked
    again on the link's meshes, so the verdicts are exactly the meshes' (the
    spheres only decide "free", which they may since they cover the meshes);
    without it a sphere hit is a collision (faster on colliding states,
    with false collisions). A link's inner spheres (inside its solid) confirm
    a hit without the meshes when they touch too; its fine spheres, where it
    has them, are asked before the meshes (or, without confirmation, before
    a hit is called a collision).
    """
    values = dict(desc.other_joints)
    values.update(other_joints or {})
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
    kin.set_frames([(s.link, np.eye(4)) for s in model.links])
    tree = kin.compiled()
    groups = []
    for s, anchor, const in zip(model.links, tree["frame_anchor"], tree["frame_const"]):
        centres = s.centres @ const[:3, :3].T + const[:3, 3]
        inner = np.asarray(s.inner_centres, dtype=float).reshape(-1, 3) @ const[:3, :3].T + const[:3, 3]
        fine = np.asarray(s.fine_centres, dtype=float).reshape(-1, 3) @ const[:3, :3].T + const[:3, 3]
        groups.append({"link": s.link, "anchor": int(anchor), "centres": np.ascontiguousarray(centres, dtype=float),
                       "radii": np.ascontiguousarray(s.radii, dtype=float),
                       "inner_centres": np.ascontiguousarray(inner, dtype=float),
                       "inner_radii": np.ascontiguousarray(s.inner_radii, dtype=float),
                       "fine_centres": np.ascontiguousarray(fine, dtype=float),
                       "fine_radii": np.ascontiguousarray(s.fine_radii, dtype=float)})
    pairs, _ = self_collision_pairs([SimpleNamespace(link=s.link) for s in model.links], desc.allowed_pairs,
                                    tree["frame_anchor"])
    return {"groups": groups, "self_pairs": pairs, "confirm": bool(confirm)}


def near_states(mesh, lower, upper, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` states close to ``mesh``'s collision boundary, on both sides of it (for agreement checks).

    Segments from a free to a colliding uniform state are bisected 8 times
    on ``mesh`` (a native World); each state is the last free or the first
    colliding end, at random. Raises ValueError when 100 rounds of uniform
    states find no free or no colliding one (e.g. a robot whose fixed parts
    touch the scene).
    """
    out = []
    empty_rounds = 0
    while len(out) < n:
        q = rng.uniform(lower, upper, size=(2048, len(lower)))
        free = mesh.is_valid_many(q)
        a, b = q[free], q[~free]
        k = min(len(a), len(b))
        if k == 0:
            empty_rounds += 1
            if empty_rounds >= 100:
                raise ValueError("no boundary to sample: every uniform state is free, or every one collides")
            continue
        a, b = a[:k], b[:k]
        lo, hi = np.zeros(k), np.ones(k)  # a + t (b - a): free at lo, colliding at hi
        for _ in range(8):
            mid = (lo + hi) / 2
            ok = mesh.is_valid_many(a + mid[:, None] * (b - a))
            lo = np.where(ok, mid, lo)
            hi = np.where(ok, hi, mid)
        side = rng.random(k) < 0.5
        t = np.where(side, lo, hi)
        out.extend(a + t[:, None] * (b - a))
    return np.array(out[:n])
