"""How far from its base a robot can reach, and the obstacles beyond it, which no state can touch.

Why: every validity check tests each moving link against each obstacle (a
bounding sphere first). A scene of 10,000 boxes out of reach made planning
~250x slower for nothing. The obstacles a robot cannot reach are dropped
once, when a checker is built, so the checks see only the rest.

The bound is conservative, from the compiled kinematic tree alone (no
sampling): a point ``p`` riding on actuated joint ``i`` is at most
``offset(i) + |p|`` from the base origin, where ``offset(i)`` adds up, from
the root down, each joint's constant translation ``|pre|`` and, for a
prismatic joint, its largest travel ``max(|lower|, |upper|)``; rotations keep
lengths. A body's farthest point is its bounding sphere's centre plus its
radius. An obstacle is kept unless its own bounding sphere lies entirely
beyond the reach plus :data:`MARGIN`.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from .kinematics import Kinematics

#: metres added to the reach before an obstacle counts as out of it (rounding, contact tolerances)
MARGIN = 0.05


def reach(desc, other_values: dict[str, float], bodies: Iterable[tuple[str, np.ndarray, float]]) -> float:
    """The largest distance from the base origin of any point of ``bodies``, over all joint values.

    ``bodies``: ``(link, centre in the link frame, radius)`` spheres that
    cover the robot's collision geometry.
    """
    bodies = list(bodies)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, other_values)
    kin.set_frames([(link, np.eye(4)) for link, _, _ in bodies])
    tree = kin.compiled()
    lower, upper = np.asarray(desc.lower, dtype=float), np.asarray(desc.upper, dtype=float)
    offset = np.zeros(len(tree["parent"]) + 1)      # last entry: the root (anchor -1)
    for i, parent in enumerate(tree["parent"]):
        travel = 0.0
        if tree["is_prismatic"][i]:
            q = tree["qindex"][i]
            travel = max(abs(lower[q]), abs(upper[q]))
        offset[i] = offset[parent] + float(np.linalg.norm(tree["pre"][i][:3, 3])) + travel
    out = 0.0
    for (_, centre, radius), anchor, const in zip(bodies, tree["frame_anchor"], tree["frame_const"]):
        at = const[:3, :3] @ np.asarray(centre, dtype=float) + const[:3, 3]
        out = max(out, offset[anchor] + float(np.linalg.norm(at)) + float(radius))
    return out


def geometry_bodies(geometries) -> list[tuple[str, np.ndarray, float]]:
    """Each link geometry's bounding sphere, in its link's frame."""
    out = []
    for g in geometries:
        c, r = g.shape.bounding_sphere()
        out.append((g.link, g.origin[:3, :3] @ c + g.origin[:3, 3], r))
    return out


def within_reach(obstacles: list, radius: float) -> list:
    """The obstacles whose bounding sphere comes within ``radius`` + :data:`MARGIN` of the base origin."""
    kept = []
    for o in obstacles:
        c, r = o.shape.bounding_sphere()
        pose = np.asarray(o.pose, dtype=float)
        if np.linalg.norm(pose[:3, :3] @ c + pose[:3, 3]) - r <= radius + MARGIN:
            kept.append(o)
    return kept
