"""The sphere model of a robot as the native World takes it (``_native.World(..., spheres=...)``)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ...robot.description import RobotDescription
from ...robot.kinematics import Kinematics
from ...robot.spheres import SphereModel


def sphere_arrays(desc: RobotDescription, model: SphereModel, other_joints: dict[str, float] | None = None) -> dict:
    """Each link's spheres with centres in the frame of the joint it rides on, and the link pairs to test.

    Self pairs follow the mesh checker's rule: different links, not allowed
    to touch, not rigidly attached.
    """
    from .engine import self_pairs

    values = dict(desc.other_joints)
    values.update(other_joints or {})
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
    kin.set_frames([(s.link, np.eye(4)) for s in model.links])
    tree = kin.compiled()
    groups = []
    for s, anchor, const in zip(model.links, tree["frame_anchor"], tree["frame_const"]):
        centres = s.centres @ const[:3, :3].T + const[:3, 3]
        groups.append({"link": s.link, "anchor": int(anchor), "centres": np.ascontiguousarray(centres, dtype=float),
                       "radii": np.ascontiguousarray(s.radii, dtype=float)})
    pairs = self_pairs([SimpleNamespace(link=s.link) for s in model.links], desc.allowed_pairs, tree["frame_anchor"])
    return {"groups": groups, "self_pairs": pairs}
