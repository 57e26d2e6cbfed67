"""Allowed-collision pairs for a robot without an SRDF, computed from random configurations.

As MoveIt's setup assistant does: a link pair may be left unchecked when the
links are adjacent in the kinematic tree (joined by one joint), when they
collide in (nearly) every sampled configuration ("always": they are built
into each other), or, optionally, when they never collide in any sample.
"""

from __future__ import annotations

from collections import Counter

import fcl
import numpy as np

from .description import RobotDescription
from .kinematics import Kinematics
from .links import link_geometries


def compute_allowed_pairs(desc: RobotDescription, samples: int = 2000, seed: int = 0,
                          always_fraction: float = 0.95, include_never: bool = False) -> dict[str, list]:
    """Pairs of links by reason: ``adjacent``, ``always`` and (optionally) ``never``."""
    geoms = link_geometries(desc)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, desc.other_joints)
    kin.set_frames([(g.link, g.origin) for g in geoms])
    objs = [fcl.CollisionObject(g.shape.to_fcl(), fcl.Transform()) for g in geoms]
    links = sorted({g.link for g in geoms})
    adjacent = {frozenset((j.parent, j.child)) for j in desc.urdf_joints}
    pairs = [(i, j) for i in range(len(geoms)) for j in range(i + 1, len(geoms))
             if geoms[i].link != geoms[j].link]
    hits: Counter = Counter()
    rng = np.random.default_rng(seed)
    req = fcl.CollisionRequest()
    for q in rng.uniform(desc.lower, desc.upper, size=(samples, desc.dof)):
        frames = kin.frames(q[None])[0]
        for obj, t in zip(objs, frames):
            obj.setTransform(fcl.Transform(t[:3, :3], t[:3, 3]))
        seen = set()
        for i, j in pairs:
            key = frozenset((geoms[i].link, geoms[j].link))
            if key in seen:
                continue
            if fcl.collide(objs[i], objs[j], req, fcl.CollisionResult()):
                seen.add(key)
        hits.update(seen)
    out = {"adjacent": [], "always": [], "never": []}
    for a_i, a in enumerate(links):
        for b in links[a_i + 1:]:
            key = frozenset((a, b))
            if key in adjacent:
                out["adjacent"].append([a, b])
            elif hits[key] >= always_fraction * samples:
                out["always"].append([a, b])
            elif include_never and hits[key] == 0:
                out["never"].append([a, b])
    return out
